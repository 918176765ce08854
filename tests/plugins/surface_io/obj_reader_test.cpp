#include "readers.h"
#include "surface_reader.h"
#include "surface_test_util.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::viz;
using namespace adit::surface_io::test;

namespace {
ImportedData obj(const std::string& text) {
  SilentProgress progress;
  return read_obj("t.obj", text, progress);
}
}  // namespace

TEST_CASE("icosphere assets read closed with the expected counts and volume") {
  SilentProgress progress;
  // An icosphere of level L has 10*4^L + 2 nodes and 20*4^L triangles.
  for (int level = 0; level <= 3; ++level) {
    auto data = read_surface_file(asset("icosphere_" + std::to_string(level) + ".obj"),
                                  AxisMapping(), progress);
    REQUIRE(data.surfaces.size() == 1);
    const TriangleSurface& s = data.surfaces[0];
    std::size_t four_l = std::size_t(1) << (2 * level);
    CHECK(s.vertices.size() == 10 * four_l + 2);
    CHECK(s.triangles.size() == 20 * four_l);
    CHECK(closed_and_consistent(s));
    CHECK(signed_volume(s) > 0);
    CHECK(s.name == "icosphere_" + std::to_string(level));
  }
  // Level 0 is the icosahedron inscribed in the unit sphere: edge
  // a = 1 / sin(2 pi / 5), volume 5 (3 + sqrt 5) a^3 / 12 (closed form; the
  // file holds 16 significant digits, so 1e-12 relative is generous).
  auto data = read_surface_file(asset("icosphere_0.obj"), AxisMapping(), progress);
  const double a = 1.0 / std::sin(2 * std::acos(-1.0) / 5);
  CHECK(signed_volume(data.surfaces[0]) ==
        Approx(5 * (3 + std::sqrt(5.0)) * a * a * a / 12).epsilon(1e-12));
}

TEST_CASE("box and cylinder assets are closed and outward") {
  SilentProgress progress;
  for (const char* name : {"box.obj", "cylinder.obj"}) {
    auto data = read_surface_file(asset(name), AxisMapping(), progress);
    REQUIRE(data.surfaces.size() == 1);
    CHECK(closed_and_consistent(data.surfaces[0]));
    CHECK(signed_volume(data.surfaces[0]) > 0);
  }
  auto box = read_surface_file(asset("box.obj"), AxisMapping(), progress);
  CHECK(signed_volume(box.surfaces[0]) == Approx(2.0).epsilon(1e-15));  // 2 x 1 x 1, exact coordinates
}

TEST_CASE("OBJ groups and objects become named surfaces with their own nodes") {
  auto data = obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "o first\nf 1 2 3\n"
      "g second part\nf 1/1 3/2/1 4//2\n"
      "o first\nf 1 2 4\n");
  REQUIRE(data.surfaces.size() == 2);
  CHECK(data.surfaces[0].name == "first");
  CHECK(data.surfaces[0].triangles.size() == 2);
  CHECK(data.surfaces[0].vertices.size() == 4);
  CHECK(data.surfaces[1].name == "second part");
  REQUIRE(data.surfaces[1].triangles.size() == 1);
  CHECK(data.surfaces[1].vertices.size() == 3);  // only the nodes it uses
  const auto& s = data.surfaces[1];
  CHECK(s.vertices[s.triangles[0][2]] == Vec3{0, 0, 1});
}

TEST_CASE("OBJ polygons are fanned and negative indices are relative") {
  auto data = obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n");
  REQUIRE(data.surfaces.size() == 1);
  const auto& t = data.surfaces[0].triangles;
  REQUIRE(t.size() == 2);
  CHECK(t[0] == Triangle{0, 1, 2});
  CHECK(t[1] == Triangle{0, 2, 3});
}

TEST_CASE("OBJ errors name the file and the line") {
  std::string text = "# header\n";
  for (int i = 0; i < 40; ++i) text += "v " + std::to_string(i) + " 0 0\n";
  text += "f 1 2 3\nf 1 2 57\n";  // line 43
  CHECK_THROWS_WITH(obj(text), "t.obj:43: face index 57 out of range (40 vertices)");
  CHECK_THROWS_WITH(obj("v 0 0 nan\n"), "t.obj:1: z coordinate 'nan' is not a finite number");
  CHECK_THROWS_WITH(obj("v 0 inf 0\n"), "t.obj:1: y coordinate 'inf' is not a finite number");
  CHECK_THROWS_WITH(obj("v 0 1e999 0\n"), Catch::Contains("t.obj:1: y coordinate"));
  CHECK_THROWS_WITH(obj("v 0 0\n"), "t.obj:1: vertex needs three coordinates");
  CHECK_THROWS_WITH(obj("v 0 0 0\nv 1 0 0\nf 1 2\n"), Catch::Contains("t.obj:3: face needs at least three"));
  CHECK_THROWS_WITH(obj("v 0 0 0\nf 0 1 1\n"), Catch::Contains("t.obj:2: face index 0 out of range"));
  CHECK_THROWS_WITH(obj("v 1 2 3\n"), "t.obj: no faces found");
  CHECK_THROWS_WITH(obj("v 1 2 x3\n"), "t.obj:1: z coordinate 'x3' is not a number");
}

TEST_CASE("OBJ faces with a repeated node are skipped with a warning") {
  auto data = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\n");
  CHECK(data.surfaces[0].triangles.size() == 1);
  REQUIRE(data.warnings.size() == 1);
  CHECK_THAT(data.warnings[0], Catch::Contains("skipped 1"));
}

TEST_CASE("OBJ coordinates at mine scale are kept exactly") {
  auto data = obj("v 478123.125 6772001.5 -1234.0625\nv 478124 6772001.5 -1234\nv 478123 6772002 -1234\nf 1 2 3\n");
  CHECK(data.surfaces[0].vertices[0] == Vec3{478123.125, 6772001.5, -1234.0625});
}
