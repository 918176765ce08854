#include "core/mesh/surface_edges.h"
#include "core/mesh/surface_weld.h"
#include "mesh_invariants.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

// Unit cube as six two-triangle faces, each its own part (24 nodes),
// outward; a part's nodes shifted by less than the tolerance still weld.
std::vector<TriangleSurface> cube_faces(double jitter, Vec3 offset = {}) {
  const Vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<TriangleSurface> parts;
  for (int f = 0; f < 6; ++f) {
    TriangleSurface s;
    for (int k = 0; k < 4; ++k) s.vertices.push_back(offset + c[quads[f][k]] + Vec3{jitter * f, -jitter * k, 0});
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    parts.push_back(s);
  }
  return parts;
}

}  // namespace

TEST_CASE("welding merges coincident nodes within the tolerance", "[mesh]") {
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{1e6, -2e6, 500}}) {
    const auto parts = cube_faces(1e-9, offset);
    std::size_t merged = 0;
    TriangleSurface s = weld_parts(parts, 1e-7, &merged);
    CHECK(s.vertices.size() == 8);
    CHECK(merged == 16);
    CHECK(test::closed_and_oriented(s));
    CHECK(test::euler_characteristic(s) == 2);
    CHECK(test::signed_volume(s) == Approx(1.0).epsilon(1e-6));
  }
  // Farther apart than the tolerance: nothing merges.
  const TriangleSurface apart = weld_parts(cube_faces(1e-3), 1e-7);
  CHECK(apart.vertices.size() > 8);
  CHECK_FALSE(test::closed_and_oriented(apart));
}

TEST_CASE("orientation is made consistent and outward", "[mesh]") {
  TriangleSurface s = weld_parts(cube_faces(0), 1e-9);
  std::swap(s.triangles[3][1], s.triangles[3][2]);  // one triangle wrong
  for (auto& t : s.triangles) std::swap(t[1], t[2]);  // and all inside out
  REQUIRE_FALSE(test::closed_and_oriented(s));
  orient_outward(s);
  CHECK(test::closed_and_oriented(s));
  CHECK(test::signed_volume(s) == Approx(1.0));
}

TEST_CASE("a node on another part's open edge splits that edge's triangle", "[mesh]") {
  // Square (0,0)-(2,2) as two triangles; beside it a triangle fan using the
  // midpoint (2, 1) of the square's right edge: a T-junction.
  TriangleSurface left{"", "", {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, {{0, 1, 2}, {0, 2, 3}}, {}, {}};
  TriangleSurface right{"", "", {{2, 0, 0}, {4, 1, 0}, {2, 2, 0}, {2, 1, 0}}, {{0, 1, 3}, {3, 1, 2}}, {}, {}};
  TriangleSurface s = weld_parts({left, right}, 1e-9);
  CHECK(repair_t_junctions(s, 1e-9) == 1);
  // Now the only open edges are the outline: 3 of the square's sides and
  // the fan's 2 outer edges; the split right side is shared.
  CHECK(test::open_edge_count(s) == 5);
  CHECK(test::area(s) == Approx(4 + 2));
  CHECK_FALSE(test::has_degenerate_triangle(s));
}

TEST_CASE("open edges run as their triangle runs them", "[mesh]") {
  TriangleSurface s{"", "", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, {}, {}};
  const auto open = open_edges(s);
  REQUIRE(open.size() == 3);
  CHECK(open[0].from == 0);
  CHECK(open[0].to == 1);
}
