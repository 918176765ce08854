// The array importer through the built plugin: a DatasetImporter (SDK 2.2)
// that tells sensors, rays and grid points apart by their headers, and
// whose plain read gives what ImportedData can hold.
#include "array_test_util.h"
#include "loaded_plugin.h"

#include <adit/dataset_importer.h>

using namespace adit;
using namespace adit::array::test;

namespace {

const DatasetImporter& array_importer(const adit::test::LoadedPlugin& plugin, std::unique_ptr<Component>& keep) {
  keep = plugin.create(0);
  const auto* importer = dynamic_cast<const DatasetImporter*>(keep.get());
  REQUIRE(importer);
  return *importer;
}

}  // namespace

TEST_CASE("the array importer is a DatasetImporter for .csv and .tsv") {
  adit::test::LoadedPlugin plugin("array_import.so");
  std::unique_ptr<Component> keep;
  const DatasetImporter& importer = array_importer(plugin, keep);
  CHECK(importer.id() == "adit.importer.array_csv");
  CHECK(importer.extensions() == std::vector<std::string>{".csv", ".tsv"});
  SilentProgress progress;
  const ParamValues defaults;

  const std::string sensors = write_text("sensors.csv", "name,x,y,z\nG01,1,2,3\nG02,4,5,6\n");
  const ImportedDataset s = importer.read_dataset(sensors, defaults, progress);
  REQUIRE(s.labelled_points.size() == 1);
  CHECK(s.labelled_points[0].labels == std::vector<std::string>{"G01", "G02"});
  CHECK(s.grids.empty());
  const ImportedData plain_sensors = importer.read(sensors, defaults, progress);
  REQUIRE(plain_sensors.point_sets.size() == 1);
  CHECK(plain_sensors.point_sets[0].positions.size() == 2);

  const std::string rays = write_text("rays.csv", "sx,sy,sz,rx,ry,rz\n1,2,3,4,5,6\n");
  const ImportedDataset r = importer.read_dataset(rays, defaults, progress);
  REQUIRE(r.segment_sets.size() == 1);
  CHECK(r.segment_sets[0].ends[0] == Vec3{4, 5, 6});
  const ImportedData plain_rays = importer.read(rays, defaults, progress);
  REQUIRE(plain_rays.polylines.size() == 1);
  CHECK(plain_rays.polylines[0].points.size() == 2);

  const std::string grid = write_text("grid.csv", "x,y,z,velocity\n0,0,0,1\n1,0,0,2\n");
  const ImportedDataset g = importer.read_dataset(grid, defaults, progress);
  REQUIRE(g.grids.size() == 1);
  CHECK(g.grids[0].dims == std::array<int, 3>{2, 1, 1});
  const ImportedData plain_grid = importer.read(grid, defaults, progress);
  REQUIRE(plain_grid.point_sets.size() == 1);
  CHECK(plain_grid.point_sets[0].positions[1] == Vec3{1, 0, 0});
  CHECK(plain_grid.point_sets[0].attributes.find("velocity")->values == std::vector<double>{1, 2});

  // A content named by the parameter wins over the header.
  ParamValues as_grid;
  as_grid.set("content", std::string("grid"));
  CHECK_THROWS_WITH(importer.read_dataset(sensors, as_grid, progress),
                    Catch::Contains("sensors.csv:2: column 'name': 'G01' is not a number"));
}
