// Snapping to an existing vertex: within the angle, the nearest in angle,
// nothing behind the eye, at the origin and at mine coordinates.
#include "core/modelling/vertex_snap.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace adit;
using namespace adit::core;

TEST_CASE("a click snaps to the vertex nearest its ray within the angle", "[modelling][snap]") {
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{5.3e5, 7.1e6, -850}}) {
    const Vec3 eye = offset + Vec3{0, 0, 100};
    const Vec3 down{0, 0, -1};
    // 0.5 m off the ray at 100 m: 0.005 rad; 2 m off: 0.02 rad.
    const std::vector<Vec3> vertices{offset + Vec3{2, 0, 0}, offset + Vec3{0.5, 0, 0},
                                     offset + Vec3{0, 0, 200}};  // behind the eye
    const auto snapped = nearest_vertex_on_ray(vertices, eye, down, 0.01);
    REQUIRE(snapped);
    CHECK(*snapped == vertices[1]);  // exactly the vertex, not a projection
    CHECK_FALSE(nearest_vertex_on_ray(vertices, eye, down, 0.004));  // both outside
    CHECK(*nearest_vertex_on_ray(vertices, eye, down, 0.05) ==
          vertices[1]);  // nearest in angle wins
    // The same angle from two depths: the nearer one.
    const std::vector<Vec3> stacked{offset + Vec3{1, 0, 0}, offset + Vec3{0.5, 0, 50}};
    CHECK(*nearest_vertex_on_ray(stacked, eye, {0, 0, -2}, 0.05) == stacked[1]);
  }
}

TEST_CASE("vertex snap ignores bad input", "[modelling][snap]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec3> vertices{{nan, 0, 0}, {0, 0, 0}};
  CHECK(*nearest_vertex_on_ray(vertices, {0, 0, 10}, {0, 0, -1}, 0.01) == vertices[1]);
  CHECK_FALSE(nearest_vertex_on_ray(vertices, {0, 0, 10}, {0, 0, 0}, 0.01));  // no direction
  CHECK_FALSE(nearest_vertex_on_ray(vertices, {0, 0, 10}, {0, 0, -1}, 0.0));  // snapping off
  CHECK_FALSE(nearest_vertex_on_ray({}, {0, 0, 10}, {0, 0, -1}, 0.01));
}
