// Block inserts, arrays, entity coordinate systems and units on small
// synthetic drawings whose placed coordinates are worked out by hand.
#include "dxf_test_util.h"
#include "meshcheck/mesh_check.h"
#include "transform.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {

// A drawing with one block "B" (base `base`) holding a LINE (0,0)-(1,0) on
// layer 0, and the given model-space INSERT pairs.
std::string drawing_with_insert(const std::function<void(DxfText&)>& insert, Vec3 base = {0, 0, 0},
                                int insunits = -1) {
  DxfText t;
  if (insunits >= 0) t.pair(0, "SECTION").pair(2, "HEADER").pair(9, "$INSUNITS").pair(70, std::to_string(insunits)).pair(0, "ENDSEC");
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "B").pair(70, "0").point(10, base.x, base.y, base.z).pair(3, "B");
  t.pair(0, "LINE").pair(8, "0").point(10, 0, 0, 0).point(11, 1, 0, 0);
  t.pair(0, "ENDBLK").pair(8, "0");
  t.pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  insert(t);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  return t.str();
}

void check_point(Vec3 p, Vec3 expected) {
  CHECK(p.x == Approx(expected.x).margin(1e-12));
  CHECK(p.y == Approx(expected.y).margin(1e-12));
  CHECK(p.z == Approx(expected.z).margin(1e-12));
}

}  // namespace

TEST_CASE("the arbitrary axis algorithm") {
  // N = (0, 0, -1): Ax = Wy x N = (-1, 0, 0), Ay = N x Ax = (0, 1, 0):
  // the mirrored OCS of many CAD files, x flips.
  check_point(Affine::ocs_to_wcs({0, 0, -1}).apply({2, 3, 4}), {-2, 3, -4});
  check_point(Affine::ocs_to_wcs({0, 0, 1}).apply({2, 3, 4}), {2, 3, 4});
  // N = (1, 0, 0): Ax = Wz x N = (0, 1, 0), Ay = N x Ax = (0, 0, 1).
  check_point(Affine::ocs_to_wcs({1, 0, 0}).apply({2, 3, 4}), {4, 2, 3});
  // any N: orthonormal, right-handed, z along N
  const Affine a = Affine::ocs_to_wcs({0.0207, 0.3240, 0.9458});
  CHECK(a.determinant() == Approx(1.0).epsilon(1e-14));
  const Vec3 z = a.apply({0, 0, 1});
  const double n = std::sqrt(0.0207 * 0.0207 + 0.3240 * 0.3240 + 0.9458 * 0.9458);
  CHECK(z.x == Approx(0.0207 / n));
}

TEST_CASE("an INSERT scales, rotates and moves the block about its base point") {
  auto data = read_text(drawing_with_insert([](DxfText& t) {
    t.pair(0, "INSERT").pair(8, "Tunnels").pair(2, "B").point(10, 10, 20, 5)
        .pair(41, 2.0).pair(42, 3.0).pair(43, 1.0).pair(50, 90.0);
  }, {1, 0, 0}));
  REQUIRE(data.polylines.size() == 1);
  const Polyline& p = data.polylines[0];
  CHECK(p.layer == "Tunnels");  // layer 0 inherits the insert's layer
  // block (0,0)-(1,0), base (1,0): relative (-1,0)-(0,0); scaled x2: (-2,0)-(0,0);
  // rotated 90: (0,-2)-(0,0); moved: (10,18,5)-(10,20,5)
  check_point(p.points[0], {10, 18, 5});
  check_point(p.points[1], {10, 20, 5});
}

TEST_CASE("INSERT arrays: columns and rows along the rotated axes") {
  auto data = read_text(drawing_with_insert([](DxfText& t) {
    t.pair(0, "INSERT").pair(8, "0").pair(2, "B").point(10, 0, 0, 0).pair(50, 90.0)
        .pair(70, "3").pair(71, "2").pair(44, 5.0).pair(45, 7.0);
  }));
  REQUIRE(data.polylines.size() == 6);
  // cell (c, r) offset (5c, 7r) before rotation by 90: (-7r, 5c)
  std::size_t k = 0;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c, ++k) {
      check_point(data.polylines[k].points[0], {-7.0 * r, 5.0 * c, 0});
      check_point(data.polylines[k].points[1], {-7.0 * r, 5.0 * c + 1, 0});
    }
}

TEST_CASE("an INSERT with extrusion (0, 0, -1) is placed in its mirrored OCS") {
  auto data = read_text(drawing_with_insert([](DxfText& t) {
    t.pair(0, "INSERT").pair(8, "0").pair(2, "B").point(10, 4, 1, 2).point(210, 0, 0, -1);
  }));
  REQUIRE(data.polylines.size() == 1);
  // OCS (4,1,2)-(5,1,2) -> WCS (-x, y, -z)
  check_point(data.polylines[0].points[0], {-4, 1, -2});
  check_point(data.polylines[0].points[1], {-5, 1, -2});
}

TEST_CASE("nested inserts compose, and $INSUNITS converts to metres") {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "HEADER").pair(9, "$INSUNITS").pair(70, "4").pair(0, "ENDSEC");  // millimetres
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "INNER").pair(70, "0").point(10, 0, 0, 0).pair(3, "INNER");
  t.pair(0, "LINE").pair(8, "Walls").point(10, 0, 0, 0).point(11, 100, 0, 0);
  t.pair(0, "ENDBLK").pair(8, "0");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "OUTER").pair(70, "0").point(10, 0, 0, 0).pair(3, "OUTER");
  t.pair(0, "INSERT").pair(8, "0").pair(2, "INNER").point(10, 1000, 0, 0).pair(41, 2.0).pair(42, 2.0).pair(43, 2.0);
  t.pair(0, "ENDBLK").pair(8, "0");
  t.pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "INSERT").pair(8, "0").pair(2, "OUTER").point(10, 0, 500, 0).pair(50, 180.0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  auto data = read_text(t.str());
  REQUIRE(data.polylines.size() == 1);
  CHECK(data.polylines[0].layer == "Walls");
  // INNER line (0..100) x2 at +1000: (1000..1200, 0); OUTER rotated 180 at (0,500): (-1000..-1200, 500) mm
  check_point(data.polylines[0].points[0], {-1.0, 0.5, 0});
  check_point(data.polylines[0].points[1], {-1.2, 0.5, 0});
  DxfReadOptions feet;
  feet.unit = "ft";  // an explicit unit overrides the header (headers lie: Surpac writes inches for metres)
  auto in_feet = read_text(t.str(), feet);
  check_point(in_feet.polylines[0].points[0], {-1000 * 0.3048, 500 * 0.3048, 0});
}

TEST_CASE("a mirrored insert of a closed polyface keeps it outward") {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "TET").pair(70, "0").point(10, 0, 0, 0).pair(3, "TET");
  t.pair(0, "POLYLINE").pair(8, "0").pair(66, "1").point(10, 0, 0, 0).pair(70, "64").pair(71, "4").pair(72, "4");
  const double nodes[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (auto& n : nodes) t.pair(0, "VERTEX").pair(8, "0").point(10, n[0], n[1], n[2]).pair(70, "192");
  // outward faces of the tetrahedron (1-based)
  const int faces[4][3] = {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3}};
  for (auto& f : faces)
    t.pair(0, "VERTEX").pair(8, "0").point(10, 0, 0, 0).pair(70, "128").pair(71, std::to_string(f[0]))
        .pair(72, std::to_string(f[1])).pair(73, std::to_string(-f[2]));  // negative: invisible edge
  t.pair(0, "SEQEND").pair(8, "0");
  t.pair(0, "ENDBLK").pair(8, "0");
  t.pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "INSERT").pair(8, "Stope").pair(2, "TET").point(10, 0, 0, 0);
  t.pair(0, "INSERT").pair(8, "Mirrored").pair(2, "TET").point(10, 10, 0, 0).pair(41, -1.0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  auto data = read_text(t.str());
  REQUIRE(data.surfaces.size() == 2);
  for (const auto& s : data.surfaces) {
    INFO(s.name);
    CHECK(s.triangles.size() == 4);
    auto report = core::check_mesh({s});
    CHECK(report.closed);
    CHECK(report.misoriented_surfaces.empty());
  }
}

TEST_CASE("a polygon mesh closed in N becomes a tube") {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "POLYLINE").pair(8, "Shaft").pair(66, "1").point(10, 0, 0, 0).pair(70, "48").pair(71, "3").pair(72, "6");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) {
      const double a = j * std::acos(-1.0) / 3;
      t.pair(0, "VERTEX").pair(8, "Shaft").point(10, std::cos(a), std::sin(a), i).pair(70, "64");
    }
  t.pair(0, "SEQEND").pair(8, "Shaft").pair(0, "ENDSEC").pair(0, "EOF");
  auto data = read_text(t.str());
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].vertices.size() == 18);
  CHECK(data.surfaces[0].triangles.size() == 2 * 2 * 6);
  auto report = core::check_mesh({data.surfaces[0]});
  CHECK(report.open_edge_count == 12);  // the two rims of six edges
  CHECK(report.nonmanifold_edge_count == 0);
}
