// The work plane: presets from the model axes, ray intersection, grid snap
// and grid lines, at the origin and at mine coordinates (1e6 m away).
#include "core/modelling/work_plane.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::core;

namespace {


Axes axes(WorldDirection x, WorldDirection y, WorldDirection z) { return Axes{{x, y, z}}; }

}  // namespace

TEST_CASE("work plane presets follow the model axes", "[modelling][work-plane]") {
  const Axes enu;
  const WorkPlane plan = plan_plane(enu, 120);
  CHECK(plan.origin == Vec3{0, 0, 120});
  CHECK(plan.normal() == Vec3{0, 0, 1});
  const WorkPlane ns = north_south_section(enu, {35, 7, 9});
  CHECK(ns.origin == Vec3{35, 0, 0});
  CHECK(ns.u == Vec3{0, 1, 0});
  CHECK(ns.v == Vec3{0, 0, 1});
  const WorkPlane ew = east_west_section(enu, {35, 7, 9});
  CHECK(ew.origin == Vec3{0, 7, 0});
  CHECK(ew.u == Vec3{1, 0, 0});

  // x north, y east, z down: "up" is -z, "east" is +y in model coordinates.
  const Axes ned = axes(WorldDirection::North, WorldDirection::East, WorldDirection::Down);
  const WorkPlane ned_plan = plan_plane(ned, 50);
  CHECK(ned_plan.origin == Vec3{0, 0, -50});
  CHECK(ned_plan.u == Vec3{0, 1, 0});
  CHECK(ned_plan.v == Vec3{1, 0, 0});
  // A point of the section keeps the east coordinate of the point given.
  const WorkPlane ned_ns = north_south_section(ned, {3, 44, 5});
  CHECK(ned_ns.coordinates({3, 44, 5})[0] == Approx(3));
  CHECK(dot(ned_ns.normal(), ned_ns.normal()) == Approx(1));
  CHECK(std::abs(dot(Vec3{3, 44, 5} - ned_ns.origin, ned_ns.normal())) < 1e-12);
}

TEST_CASE("a plane by point and normal", "[modelling][work-plane]") {
  const WorkPlane inclined = plane_through(Axes{}, {1, 2, 3}, {0, 3, 4});
  CHECK(distance(inclined.normal(), {0, 0.6, 0.8}) < 1e-15);
  CHECK(inclined.u.z == 0.0);  // u stays horizontal
  CHECK(std::abs(dot(inclined.u, inclined.v)) < 1e-15);
  const WorkPlane flat = plane_through(Axes{}, {0, 0, 5}, {0, 0, -2});
  CHECK(distance(flat.normal(), {0, 0, -1}) < 1e-15);
  CHECK_THROWS_AS(plane_through(Axes{}, {0, 0, 0}, {0, 0, 0}), Error);
  CHECK_THROWS_AS(plane_through(Axes{}, {0, 0, 0}, {0, NAN, 1}), Error);
}

TEST_CASE("rays meet the work plane in front of the eye only", "[modelling][work-plane]") {
  const WorkPlane plan = plan_plane(Axes{}, 10);
  const auto hit = intersect(plan, {3, 4, 50}, {0.6, 0, -0.8});
  REQUIRE(hit);
  // 40 m down at slope 0.6 / 0.8: 30 m east.
  CHECK(distance(*hit, {33, 4, 10}) < 1e-12);
  CHECK_FALSE(intersect(plan, {3, 4, 50}, {1, 0, 0}));       // parallel
  CHECK_FALSE(intersect(plan, {3, 4, 50}, {0, 0, 1}));       // plane behind the eye
  CHECK_FALSE(intersect(plan, {3, 4, 10}, {0, 0, -1}));      // the eye on the plane
  CHECK(intersect(plan, {3, 4, -5}, {0, 0, 1}));             // from below
}

TEST_CASE("grid snap and grid lines", "[modelling][work-plane]") {
  const WorkPlane plan = plan_plane(Axes{}, 0);
  CHECK(snap_to_grid(plan, {12.4, -7.6, 3}, 5) == Vec3{10, -10, 0});
  CHECK(snap_to_grid(plan, {12.4, -7.6, 3}, 0) == Vec3{12.4, -7.6, 0});  // no grid: projection
  const WorkPlane ns = north_south_section(Axes{}, {7, 0, 0});
  CHECK(snap_to_grid(ns, {9, 3.6, -4.4}, 2) == Vec3{7, 4, -4});

  const std::vector<GridLine> lines = grid_lines(plan, {1, 1, 0}, 10, 5);
  // s and t from -9 to 11: lines at -5, 0, 5, 10 each way.
  REQUIRE(lines.size() == 8);
  for (const GridLine& l : lines) {
    CHECK(l.a.z == 0.0);
    CHECK(distance(l.a, l.b) == Approx(20));
  }
  CHECK(lines[1].major);  // s = 0
  CHECK_FALSE(lines[0].major);
  // A fine grid in a wide view is capped, the square shrinking about the centre.
  CHECK(grid_lines(plan, {0, 0, 0}, 1e6, 0.5, 101).size() <= 2 * 101);
  CHECK(grid_lines(plan, {0, 0, 0}, 10, 0).empty());
}

TEST_CASE("work plane at mine coordinates", "[modelling][work-plane]") {
  // 1e6 m from the origin: a double still resolves 1e-10 m there (2^-33 m),
  // so snapped nodes are exact multiples and hits are within a micrometre.
  const Vec3 mine{512345.678, 7012345.321, -845.5};
  const WorkPlane plan = plan_plane(Axes{}, -850);
  CHECK(snap_to_grid(plan, mine, 5) == Vec3{512345, 7012345, -850});
  const auto hit = intersect(plan, mine + Vec3{0, 0, 300}, {0, 0.6, -0.8});
  REQUIRE(hit);
  CHECK(distance(*hit, mine + Vec3{0, 228.375, -4.5}) < 1e-6);
  const WorkPlane ew = east_west_section(Axes{}, mine);
  CHECK(snap_to_grid(ew, mine + Vec3{1.2, 30, 0.3}, 0.5) == Vec3{512347, 7012345.321, -845.0});
  const auto section_hit = intersect(ew, mine + Vec3{0, -100, 0}, {0, 1, 0});
  REQUIRE(section_hit);
  CHECK(distance(*section_hit, mine) < 1e-6);
  for (const GridLine& l : grid_lines(plan, mine, 20, 10)) {
    CHECK(l.a.z == -850.0);
    // Each line is on a multiple of 10 m in x or in y.
    CHECK((std::fmod(l.a.x, 10.0) == 0.0 || std::fmod(l.a.y, 10.0) == 0.0));
  }
}

TEST_CASE("a polyline's own plane: presets when it is one, else point and normal", "[modelling][work-plane]") {
  const Vec3 mine{512345.678, 7012345.321, -845.5};
  const std::vector<Vec3> plan_contour{mine, mine + Vec3{12, 0, 0}, mine + Vec3{12, 8, 0}, mine + Vec3{0, 8, 0}};
  const auto plan = polyline_plane(Axes{}, plan_contour, plan_contour[2]);
  REQUIRE(plan);
  CHECK(plan->name == plan_plane(Axes{}, -845.5).name);
  CHECK(std::fabs(dot(plan->normal(), Vec3{0, 0, 1})) == Approx(1.0));
  // Grid nodes stay on round coordinates: a snap keeps the elevation.
  CHECK(snap_to_grid(*plan, mine + Vec3{3.2, 1.9, 0}, 1.0).z == -845.5);

  const std::vector<Vec3> section{mine, mine + Vec3{0, 10, 0}, mine + Vec3{0, 10, 6}, mine + Vec3{0, 2, 9}};
  const auto ns = polyline_plane(Axes{}, section, section[1]);
  REQUIRE(ns);
  CHECK(ns->name == north_south_section(Axes{}, mine).name);

  // Inclined: by point and normal, through the given point.
  const std::vector<Vec3> ramp{{0, 0, 0}, {10, 0, 0}, {10, 10, 5}, {0, 10, 5}};
  const auto inclined = polyline_plane(Axes{}, ramp, ramp[2]);
  REQUIRE(inclined);
  const Vec3 n = inclined->normal();
  CHECK(std::fabs(dot(n, Vec3{0, -0.5, 1}) / std::sqrt(1.25)) == Approx(1.0).epsilon(1e-12));
  for (const Vec3& p : ramp) CHECK(std::fabs(dot(inclined->project(p) - p, n)) < 1e-9);

  // Collinear, twisted or too short: no plane.
  CHECK_FALSE(polyline_plane(Axes{}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {0, 0, 0}));
  CHECK_FALSE(polyline_plane(Axes{}, {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 3}}, {0, 0, 0}));
  CHECK_FALSE(polyline_plane(Axes{}, {{0, 0, 0}, {10, 0, 0}}, {0, 0, 0}));
}
