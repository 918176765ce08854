#include "core/mesh/boundary_conform.h"
#include "mesh_invariants.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

// A strip along x at z = 0..1 whose bottom edge has nodes every 0.5 m from
// x = 0 to 4: its open bottom edge is what a face below must follow.
TriangleSurface strip() {
  TriangleSurface s;
  for (int k = 0; k <= 8; ++k) {
    s.vertices.push_back({0.5 * k, 0, 0});
    s.vertices.push_back({0.5 * k, 0, 1});
  }
  for (std::uint32_t k = 0; k < 8; ++k) {
    s.triangles.push_back({2 * k, 2 * k + 2, 2 * k + 3});
    s.triangles.push_back({2 * k, 2 * k + 3, 2 * k + 1});
  }
  return s;
}

}  // namespace

TEST_CASE("a face boundary takes the nodes of the built edges it runs along", "[mesh]") {
  // A floor rectangle in z = 0 whose edge y = 0 runs under the strip; its
  // other edges touch nothing and are split to the element size (1 m).
  const Polyline floor{"floor", "", {{0, 0, 0}, {0, 3, 0}, {4, 3, 0}, {4, 0, 0}}, true};
  const Polyline out = conform_boundary(floor, strip(), 0.1, 1.0);
  CHECK(out.name == "floor");
  CHECK(out.closed);
  // 8 strip segments along y = 0, and 3 + 4 + 3 segments elsewhere.
  CHECK(out.points.size() == 8 + 10);
  int on_strip = 0;
  for (const Vec3& p : out.points) {
    if (p.y == 0) {
      ++on_strip;
      CHECK(std::fmod(p.x, 0.5) == Approx(0).margin(1e-12));
    }
  }
  CHECK(on_strip == 9);
  // The direction is kept: (0,0,0) -> (0,3,0) first.
  CHECK(out.points[0] == Vec3{0, 0, 0});
  CHECK(out.points[1].y == Approx(1.0));
}

TEST_CASE("with nothing built the boundary is only split", "[mesh]") {
  const Polyline p{"p", "", {{0, 0, 0}, {3, 0, 0}, {3, 2, 0}}, true};
  const Polyline out = conform_boundary(p, TriangleSurface{}, 0.1, 1.0);
  // 3 + 2 + ceil(3.6) = 3 + 2 + 4 segments.
  CHECK(out.points.size() == 9);
}

TEST_CASE("a hole drawn as the tunnel contour takes the tunnel's resampled nodes", "[mesh]") {
  // A 'tunnel end': a 16-gon ring of radius 2 (open edges of a short tube),
  // while the user drew the hole as a 64-gon circle of the same radius.
  TriangleSurface tube;
  for (int ring = 0; ring < 2; ++ring) {
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * M_PI * k / 16;
      tube.vertices.push_back({2 * std::cos(t), 2 * std::sin(t), -1.0 * ring});
    }
  }
  for (std::uint32_t k = 0; k < 16; ++k) {
    const std::uint32_t a = k, b = (k + 1) % 16, c = 16 + (k + 1) % 16, d = 16 + k;
    tube.triangles.push_back({a, d, c});
    tube.triangles.push_back({a, c, b});
  }
  Polyline circle{"hole", "", {}, true};
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * M_PI * k / 64;
    circle.points.push_back({2 * std::cos(t), 2 * std::sin(t), 0});
  }
  // Chord sagitta of the 16-gon: 2 (1 - cos(pi/16)) = 0.038 m; tolerance 0.2.
  const Polyline out = conform_boundary(circle, tube, 0.2, 0.8);
  REQUIRE(out.points.size() == 16);
  for (const Vec3& p : out.points) {
    bool is_node = false;
    for (int k = 0; k < 16; ++k) is_node = is_node || p == tube.vertices[k];
    CHECK(is_node);
  }
}
