// A model's array datasets read on opening: sensors, rays and grid points
// through the array importer plugin (an SDK 2.2 DatasetImporter, reached
// through the registry's guarded proxy), and a velocity grid from VTK image
// data (.vti) written by the host's writer, ASCII and compressed binary;
// then drawn as sensor markers and ray segments.
#include "core/document/document.h"
#include "core/io/vtk_writer.h"
#include "render/document_loading.h"
#include "render/array_layers.h"
#include "render/document_scene.h"

#include <adit/dataset_importer.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace adit;

namespace {

const char* const kModelStart = R"({"format": "adit-model", "version": 1,
  "material": {"E": 40000.0, "nu": 0.25},
  "field_stress": {"sigma1": {"magnitude": 15, "trend": 0, "plunge": 90},
                   "sigma2": {"magnitude": 10, "trend": 90, "plunge": 0},
                   "sigma3": {"magnitude": 8, "trend": 0, "plunge": 0}},
  "datasets": [)";

fs::path folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("adit-array-datasets-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// velocity = 5000 + 10 x - 2 z, confidence = i / 3 on a 4 x 3 x 2 lattice.
Grid3D velocity_grid() {
  Grid3D grid;
  grid.name = "tomography";
  grid.origin = {1000000.5, 6000000.25, -420};
  grid.spacing = {5, 7.5, 10};
  grid.dims = {4, 3, 2};
  Field velocity{"velocity", FieldKind::Scalar, "m/s", {}};
  Field confidence{"confidence", FieldKind::Scalar, "", {}};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const Vec3 p = grid.point(i, j, k);
        velocity.values.push_back(5000 + 10 * (p.x - grid.origin.x) - 2 * p.z);
        confidence.values.push_back(i / 3.0);
      }
  grid.fields.fields = {velocity, confidence};
  return grid;
}

const core::DatasetData& dataset(const core::Document& document, const std::string& name) {
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, name);
  REQUIRE(id != core::kNoEntity);
  return std::get<core::DatasetData>(document.at(id).data);
}

}  // namespace

TEST_CASE("a model's sensors, rays, grid points and .vti grids open as datasets and are drawn") {
  const fs::path dir = folder("model");
  std::ofstream(dir / "sensors.csv") << "name;easting;northing;depth\nG01;1000000.5;6000000.25;350\nG02;1000040;6000020;380\n";
  std::ofstream(dir / "rays.csv") << "source_x,source_y,source_z,receiver_x,receiver_y,receiver_z,travel_time\n"
                                     "1000010,6000010,-400,1000000.5,6000000.25,-350,0.012\n"
                                     "1000020,6000010,-400,1000040,6000020,-380,0.009\n";
  std::ofstream(dir / "points.csv") << "x,y,z,velocity,confidence\n0,0,-400,5600,1\n10,0,-400,5500,0.5\n";
  const Grid3D grid = velocity_grid();
  core::write_vti((dir / "binary.vti").string(), grid, {}, core::VtkEncoding::Binary);
  core::write_vti((dir / "ascii.vti").string(), grid, {}, core::VtkEncoding::Ascii);
  std::ofstream(dir / "model.adit") << kModelStart << R"(
      {"name": "sensors", "file": "sensors.csv", "importer": "adit.importer.array_csv"},
      {"name": "rays", "file": "rays.csv", "importer": "adit.importer.array_csv"},
      {"name": "points", "file": "points.csv", "importer": "adit.importer.array_csv",
       "parameters": {"content": "grid"}},
      {"name": "binary", "file": "binary.vti"},
      {"name": "ascii", "file": "ascii.vti"}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents = render::read_model((dir / "model.adit").string(), registry, progress);
  for (const std::string& w : contents.warnings) UNSCOPED_INFO(w);
  REQUIRE(contents.dataset_contents.size() == 5);
  core::Document document;
  render::fill_document(contents, document);

  const core::DatasetData& sensors = dataset(document, "sensors");
  REQUIRE(sensors.labelled_points.size() == 1);
  CHECK(sensors.labelled_points[0].labels == std::vector<std::string>{"G01", "G02"});
  CHECK(sensors.labelled_points[0].positions[0] == Vec3{1000000.5, 6000000.25, -350});
  const core::DatasetData& rays = dataset(document, "rays");
  REQUIRE(rays.segment_sets.size() == 1);
  CHECK(rays.segment_sets[0].ends[1] == Vec3{1000040, 6000020, -380});
  CHECK(rays.segment_sets[0].attributes.find("travel_time")->values == std::vector<double>{0.012, 0.009});
  const core::DatasetData& points = dataset(document, "points");
  REQUIRE(points.grids.size() == 1);
  CHECK(points.grids[0].dims == std::array<int, 3>{2, 1, 1});
  CHECK(points.grids[0].fields.find("confidence")->values == std::vector<double>{1, 0.5});

  for (const char* name : {"binary", "ascii"}) {
    INFO(name);
    const core::DatasetData& vti = dataset(document, name);
    REQUIRE(vti.grids.size() == 1);
    const Grid3D& read = vti.grids[0];
    CHECK(read.dims == grid.dims);
    CHECK(read.origin == grid.origin);  // 1e6 m offsets kept to the bit
    CHECK(read.spacing == grid.spacing);
    CHECK(read.fields.find("velocity")->values == grid.fields.find("velocity")->values);
    CHECK(read.fields.find("confidence")->values == grid.fields.find("confidence")->values);
  }

  const render::Scene scene = render::scene_from_document(document);
  const render::SceneLayer* markers = nullptr;
  const render::SceneLayer* lines = nullptr;
  for (const render::SceneLayer& layer : scene.layers) {
    if (layer.name == "sensors" && layer.kind == render::LayerKind::Glyphs) markers = &layer;
    if (layer.name == "rays" && layer.kind == render::LayerKind::Lines) lines = &layer;
  }
  REQUIRE(markers);
  REQUIRE(markers->glyphs.instances.size() == 2);
  CHECK(markers->glyphs.instances[1].origin == Vec3{1000040, 6000020, -380});
  REQUIRE(lines);
  CHECK(lines->mesh.indices.size() == 4);
  CHECK(lines->mesh.positions[0] == Vec3{1000010, 6000010, -400});
  CHECK(lines->mesh.positions[1] == Vec3{1000000.5, 6000000.25, -350});
}

TEST_CASE("irregular grid points in a model are a warning naming the file and line") {
  const fs::path dir = folder("irregular");
  std::ofstream(dir / "points.csv") << "x,y,z,velocity\n0,0,0,1\n10,0,0,2\n20,0,0,3\n33,0,0,4\n";
  std::ofstream(dir / "model.adit") << kModelStart << R"(
      {"name": "velocity", "file": "points.csv", "importer": "adit.importer.array_csv"}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents = render::read_model((dir / "model.adit").string(), registry, progress);
  REQUIRE_FALSE(contents.warnings.empty());
  CHECK_THAT(contents.warnings.back(), Catch::Contains("dataset 'velocity'") && Catch::Contains("points.csv:3: point (10, 0, 0)") &&
                                           Catch::Contains("off the regular lattice"));
}

TEST_CASE("the seismic example opens with its catalogue, sensors, rays, velocity grid and level plan") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents =
      render::read_model(ADIT_SOURCE_DIR "/assets/examples/powerhouse_seismic.adit", registry, progress);
  // The only notes: the velocity grid's empty points inside the openings.
  for (const std::string& w : contents.warnings) {
    INFO(w);
    CHECK_THAT(w, Catch::Contains("NaN cells: velocity (m/s)"));
  }
  core::Document document;
  render::fill_document(contents, document);
  CHECK(dataset(document, "events").point_sets.at(0).positions.size() == 3000);
  CHECK(dataset(document, "sensors").labelled_points.at(0).labels.size() == 12);
  CHECK(dataset(document, "rays").segment_sets.at(0).starts.size() == 360);
  const Grid3D& velocity = dataset(document, "velocity").grids.at(0);
  CHECK(velocity.name == "powerhouse_velocity");
  CHECK(velocity.dims == std::array<int, 3>{19, 17, 13});
  CHECK(velocity.fields.find("velocity"));
  CHECK(velocity.fields.find("confidence"));
  CHECK(document.find_by_name(core::EntityKind::PolylineSet, "level 10 drawing") != core::kNoEntity);
  CHECK(document.find_by_name(core::EntityKind::VisualLayer, "level 10") != core::kNoEntity);
}

TEST_CASE("picking a sensor gives its name and attributes, the nearest marker along the ray") {
  core::Document document;
  core::DatasetData data;
  LabelledPoints sensors;
  sensors.positions = {{1000000, 6000000, -300}, {1000040, 6000000, -300}, {1000000, 6000000, -340}};
  sensors.labels = {"G01", "G02", "G03"};
  sensors.attributes.fields.push_back({"gain", FieldKind::Scalar, "", {1.5, 2.5, 3.5}});
  data.labelled_points.push_back(sensors);
  document.add("array", std::move(data));
  // Markers are 1/40 of the 56.6 m extent across: radius 0.707 m.
  const double radius = 0.5 * render::sensor_marker_size(sensors);
  CHECK(radius == Approx(std::hypot(40.0, 40.0) / 80));

  // Looking down on G01 from 100 m above: G01 first, G03 behind it.
  const render::Ray down{{1000000.3, 6000000, -200}, {0, 0, -1}};
  const auto top = render::pick_sensor(document, down);
  REQUIRE(top);
  CHECK(top->dataset == "array");
  CHECK(top->name == "G01");
  CHECK(top->distance == Approx(100 - std::sqrt(radius * radius - 0.09)));
  REQUIRE(top->attributes.size() == 1);
  CHECK(top->attributes[0] == std::pair<std::string, double>{"gain", 1.5});
  // From below, G03 is the nearer.
  const auto bottom = render::pick_sensor(document, {{1000000, 6000000, -400}, {0, 0, 1}});
  REQUIRE(bottom);
  CHECK(bottom->name == "G03");
  // Past the markers' radius, and behind the eye: nothing.
  CHECK_FALSE(render::pick_sensor(document, {{1000000 + radius * 1.01, 6000000, -200}, {0, 0, -1}}));
  CHECK_FALSE(render::pick_sensor(document, {{1000000, 6000000, -200}, {0, 0, 1}}));
}
