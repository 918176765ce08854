// The samples an interpolator fits: from a CSV (rows refused with their
// line and column), from a point set's attribute and from a grid's nodes
// (NaN values and nodes inside an opening left out).
#include "core/interpolation/scattered_samples.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace adit;
using namespace adit::core;
namespace fs = std::filesystem;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "adit_scattered_samples_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST_CASE("read_samples_csv reads x, y, z and the field, and names the line of a bad row",
          "[interpolation]") {
  const fs::path good =
      write("good.csv", "# overcoring\nid,X,y,z,sigma v\n1,6000000.125,2,3,10.5\n\n2,4,5,6,-1\n");
  const ScatteredSamples s = read_samples_csv(good.string(), "sigma v");
  REQUIRE(s.points.size() == 2);
  CHECK(s.points[0] == Vec3{6000000.125, 2, 3});
  CHECK(s.values == std::vector<double>{10.5, -1});

  CHECK_THROWS_WITH(
      read_samples_csv(good.string(), "Sigma v"),
      Catch::Contains("no column 'Sigma v'") && Catch::Contains("columns: id, X, y, z, sigma v"));
  const fs::path bad = write("bad.csv", "x,y,z,v\n1,2,3,4\n1,2,x3,4\n");
  CHECK_THROWS_WITH(read_samples_csv(bad.string(), "v"),
                    Catch::Contains("bad.csv:3: column 'z': 'x3' is not a number"));
  const fs::path short_row = write("short.csv", "x,y,z,v\n1,2,3\n");
  CHECK_THROWS_WITH(read_samples_csv(short_row.string(), "v"),
                    Catch::Contains("short.csv:2: 3 columns"));
  const fs::path header_only = write("header.csv", "x,y,z,v\n");
  CHECK_THROWS_WITH(read_samples_csv(header_only.string(), "v"), Catch::Contains("no data rows"));
  CHECK_THROWS_WITH(read_samples_csv("/nonexistent/s.csv", "v"),
                    Catch::Contains("cannot be opened"));
}

TEST_CASE("samples_from_points takes a scalar attribute and leaves NaN rows out",
          "[interpolation]") {
  PointSet events;
  events.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  events.attributes.fields.push_back(
      {"magnitude", FieldKind::Scalar, "", {1.5, std::nan(""), -0.5}});
  events.attributes.fields.push_back(
      {"direction", FieldKind::Vector, "", std::vector<double>(9, 0.0)});
  const ScatteredSamples s = samples_from_points(events, "magnitude", "dataset 'events'");
  CHECK(s.points == std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}});
  CHECK(s.values == std::vector<double>{1.5, -0.5});
  CHECK_THROWS_WITH(samples_from_points(events, "energy", "dataset 'events'"),
                    Catch::Equals("dataset 'events': no scalar 'energy' (it has magnitude)"));
  events.attributes.fields[0].values = {std::nan(""), std::nan(""), std::nan("")};
  CHECK_THROWS_WITH(samples_from_points(events, "magnitude", "dataset 'events'"),
                    Catch::Contains("no point has a value of 'magnitude'"));
}

TEST_CASE("samples_from_grid takes the nodes outside openings with a value", "[interpolation]") {
  Grid3D grid;
  grid.origin = {10, 20, 30};
  grid.spacing = {2, 3, 1};
  grid.dims = {2, 2, 1};
  grid.mask = {0, 1, 0, 0};
  grid.fields.fields.push_back(
      {"velocity", FieldKind::Scalar, "m/s", {5000, 5100, std::nan(""), 5300}});
  const ScatteredSamples s = samples_from_grid(grid, "velocity", "dataset 'velocity'");
  CHECK(s.points == std::vector<Vec3>{{10, 20, 30}, {12, 23, 30}});
  CHECK(s.values == std::vector<double>{5000, 5300});
  CHECK_THROWS_WITH(samples_from_grid(grid, "confidence", "dataset 'velocity'"),
                    Catch::Contains("no scalar 'confidence' (it has velocity)"));
}
