// The array readers on small files: sensors, rays and grid points, with the
// lines named in their errors, NaN cells counted per column and the
// lattice of grid points found in any row order.
#include "array_readers.h"
#include "array_test_util.h"

#include <adit/error.h>

#include <cmath>

using namespace adit;
using namespace adit::array::test;

namespace {

LabelledPoints sensors(const std::string& text, std::vector<std::string>& warnings) {
  const std::string path = write_text("sensors.csv", text);
  return array::read_sensors(path, text, {}, warnings);
}

SegmentSet rays(const std::string& text, std::vector<std::string>& warnings) {
  const std::string path = write_text("rays.csv", text);
  return array::read_rays(path, text, warnings);
}

Grid3D grid(const std::string& text, std::vector<std::string>& warnings) {
  const std::string path = write_text("grid.csv", text);
  return array::read_grid_points(path, text, warnings);
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  for (const std::string& w : warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("sensors: names, positions in double precision, depth down and other columns kept") {
  std::vector<std::string> warnings;
  const LabelledPoints s = sensors(
      "# array of the powerhouse\nStation;Easting (m);Northing (m);Depth (m);Gain\n"
      "G01;1000000.125;6000000.5;350;2.5\nG02;1000010;6000020;NaN;1\nG03;1000020;6000030;360;nan\n",
      warnings);
  REQUIRE(s.positions.size() == 2);
  CHECK(s.labels == std::vector<std::string>{"G01", "G03"});
  CHECK(s.positions[0].x == 1000000.125);
  CHECK(s.positions[0].y == 6000000.5);
  CHECK(s.positions[0].z == -350.0);
  const Field* gain = s.attributes.find("Gain");
  REQUIRE(gain);
  REQUIRE(gain->values.size() == 2);
  CHECK(gain->values[0] == 2.5);
  CHECK(std::isnan(gain->values[1]));
  CHECK(has_warning(warnings, "1 rows without a name or coordinates skipped"));
  CHECK(has_warning(warnings, "NaN cells: Depth (m) 1, Gain 1"));
}

TEST_CASE("sensors: a bad number, a second sensor of one name and no usable row are refused with the line") {
  std::vector<std::string> warnings;
  CHECK_THROWS_WITH(sensors("name,x,y,z\nA,1,2,3\nB,1,2,oops\n", warnings),
                    Catch::Contains("sensors.csv:3: column 'z': 'oops' is not a number"));
  CHECK_THROWS_WITH(sensors("name,x,y,z\nA,1,2,3\n\nA,4,5,6\n", warnings),
                    Catch::Contains("sensors.csv:4: sensor 'A' again (first on line 2)"));
  CHECK_THROWS_WITH(sensors("name,x,y,z\nA,nan,2,3\n", warnings),
                    Catch::Contains("sensors.csv: no sensor with a name and three coordinates"));
  CHECK_THROWS_WITH(sensors("x,y,z\n1,2,3\n", warnings), Catch::Contains("sensors.csv:1: no sensor name column"));
  CHECK_THROWS_WITH(sensors("name,x,y,z\nA,1,2\n", warnings),
                    Catch::Contains("sensors.csv:2: 3 cells, the header has 4"));
  CHECK_THROWS_WITH(sensors("name,x,y,z\n", warnings), Catch::Contains("sensors.csv: no data rows"));
  CHECK_THROWS_WITH(sensors("", warnings), Catch::Contains("sensors.csv: empty file"));
}

TEST_CASE("rays: source and receiver ends, numeric attributes kept, text columns left out") {
  std::vector<std::string> warnings;
  const SegmentSet r = rays(
      "event_id,source_x,source_y,source_z,receiver_x,receiver_y,receiver_z,sensor,travel_time (s)\n"
      "e1,10,20,-300,0,0,-250,G01,0.0125\n"
      "e2,11,21,-301,,0,-250,G02,0.02\n"
      "e3,12,22,-302,5,6,-250,G03,NaN\n",
      warnings);
  REQUIRE(r.starts.size() == 2);
  CHECK(r.starts[0] == Vec3{10, 20, -300});
  CHECK(r.ends[0] == Vec3{0, 0, -250});
  CHECK(r.ends[1] == Vec3{5, 6, -250});
  const Field* time = r.attributes.find("travel_time (s)");
  REQUIRE(time);
  CHECK(time->values[0] == 0.0125);
  CHECK(std::isnan(time->values[1]));
  CHECK_FALSE(r.attributes.find("sensor"));
  CHECK(has_warning(warnings, "1 rows without both ends skipped"));
  CHECK(has_warning(warnings, "NaN cells: receiver_x 1, travel_time (s) 1"));

  const SegmentSet short_names = rays("sx sy sz rx ry rz\n1 2 3 4 5 6\n", warnings);
  CHECK(short_names.ends.at(0) == Vec3{4, 5, 6});
  CHECK_THROWS_WITH(rays("source_x,source_y,source_z,x,y,z\n1,2,3,4,5,6\n", warnings),
                    Catch::Contains("rays.csv:1: no ray receiver coordinate columns"));
  CHECK_THROWS_WITH(rays("sx,sy,sz,rx,ry,rz,t\n1,2,3,4,5,6,0.1\n1,2,3,4,5,6,x\n", warnings),
                    Catch::Contains("rays.csv:3: column 't': 'x' is not a number"));
}

namespace {

// Rows of a 3 x 2 x 2 lattice at (100 + 10 i, -50 + 5 j, -400 + 20 k) with
// velocity = 5000 + i + 10 j + 100 k and confidence = 0.1 * (i + j + k),
// listed in reverse order.
std::string lattice_rows() {
  std::string text = "x,y,z,velocity (m/s),confidence\n";
  for (int k = 1; k >= 0; --k)
    for (int j = 1; j >= 0; --j)
      for (int i = 2; i >= 0; --i)
        text += std::to_string(100 + 10 * i) + "," + std::to_string(-50 + 5 * j) + "," +
                std::to_string(-400 + 20 * k) + "," + std::to_string(5000 + i + 10 * j + 100 * k) + "," +
                std::to_string(0.1 * (i + j + k)) + "\n";
  return text;
}

}  // namespace

TEST_CASE("grid points: the lattice is found in any row order and each field lands on its node") {
  std::vector<std::string> warnings;
  const Grid3D g = grid(lattice_rows(), warnings);
  CHECK(g.dims == std::array<int, 3>{3, 2, 2});
  CHECK(g.origin == Vec3{100, -50, -400});
  CHECK(g.spacing == Vec3{10, 5, 20});
  const Field* velocity = g.fields.find("velocity");
  const Field* confidence = g.fields.find("confidence");
  REQUIRE(velocity);
  REQUIRE(confidence);
  CHECK(velocity->unit == "m/s");
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        CHECK(velocity->values[g.index(i, j, k)] == 5000 + i + 10 * j + 100 * k);
        CHECK(confidence->values[g.index(i, j, k)] == Approx(0.1 * (i + j + k)));
      }
  CHECK(warnings.empty());
}

TEST_CASE("grid points: a flat lattice (a plan) is one node thick") {
  std::vector<std::string> warnings;
  const Grid3D g = grid("x y z v\n0 0 -300 1\n2.5 0 -300 2\n0 2.5 -300 3\n2.5 2.5 -300 4\n", warnings);
  CHECK(g.dims == std::array<int, 3>{2, 2, 1});
  CHECK(g.fields.find("v")->values == std::vector<double>{1, 2, 3, 4});
}

TEST_CASE("grid points: a point off the lattice, a node twice and a missing node are refused") {
  std::vector<std::string> warnings;
  std::string off = lattice_rows();
  off.replace(off.find("\n110,") + 1, 3, "113");  // line 3: x = 113 instead of 110
  CHECK_THROWS_WITH(grid(off, warnings),
                    Catch::Contains("grid.csv:3: point (113, -45, -380) is off the regular lattice"));
  CHECK_THROWS_WITH(grid("x,y,z,v\n0,0,0,1\n1,0,0,2\n0,0,0,3\n", warnings),
                    Catch::Contains("grid.csv:4: grid node (0, 0, 0) again (first on line 2)"));
  CHECK_THROWS_WITH(grid("x,y,z,v\n0,0,0,1\n1,0,0,2\n2,0,0,3\n0,1,0,4\n1,1,0,5\n", warnings),
                    Catch::Contains("node (2, 1, 0) is missing (5 points for 3 x 2 x 1 nodes)"));
  CHECK_THROWS_WITH(grid("x,y,z\n0,0,0\n", warnings), Catch::Contains("grid.csv:1: no value column"));
  // Scattered points are no lattice: the first one off the even spacing
  // of their range is named.
  CHECK_THROWS_WITH(grid("x,y,z,v\n0,0,0,1\n1,0,0,2\n2,0,0,2\n3.7,0,0,2\n", warnings),
                    Catch::Contains("grid.csv:3: point (1, 0, 0) is off the regular lattice of spacing 1.23333"));
}

TEST_CASE("grid points: NaN values are kept and counted, rows without coordinates skipped") {
  std::vector<std::string> warnings;
  const Grid3D g = grid("x,y,z,v\n0,0,0,1\n1,0,0,NaN\n,,,5\n", warnings);
  CHECK(g.dims == std::array<int, 3>{2, 1, 1});
  CHECK(std::isnan(g.fields.find("v")->values[1]));
  CHECK(has_warning(warnings, "1 rows without coordinates skipped"));
  CHECK(has_warning(warnings, "NaN cells: x 1, y 1, z 1, v 1"));
}

TEST_CASE("content detection from the header") {
  const auto detect = [](const std::string& text) {
    return array::detect_content(write_text("detect.csv", text), text);
  };
  CHECK(detect("name,x,y,z\nA,1,2,3\n") == "sensors");
  CHECK(detect("sx,sy,sz,rx,ry,rz\n1,2,3,4,5,6\n") == "rays");
  CHECK(detect("x,y,z,velocity\n1,2,3,4\n") == "grid");
}
