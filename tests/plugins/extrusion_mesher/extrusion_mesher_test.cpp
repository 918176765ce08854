#include "extrusion_mesher.h"
#include "mesh_invariants.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using adit::extrusion::ExtrusionMesher;

namespace {

Polyline square(double side) {
  const double s = side / 2;
  return {"square", "", {{-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}}, true};
}

Polyline circle(double radius, int n, Vec3 centre = {}) {
  Polyline p{"circle", "", {}, true};
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    p.points.push_back(centre + Vec3{radius * std::cos(t), radius * std::sin(t), 0});
  }
  return p;
}

// Volume of an open tube with axis through `origin` along unit `axis`: the
// flux of F = (p - (p.axis) axis) / 2 (divergence 1, parallel to the end
// caps) through the lateral triangles. Exact for flat triangles, F linear.
double tube_volume(const TriangleSurface& s, Vec3 origin, Vec3 axis) {
  double v = 0;
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    const Vec3 g = (1.0 / 3) * (a + b + c) - origin;
    const Vec3 f = 0.5 * (g - dot(g, axis) * axis);
    v += dot(f, cross(b - a, c - a)) / 2;
  }
  return v;
}

ParamValues size(double h) {
  ParamValues p;
  p.set("element_size", h);
  return p;
}

// Arched tunnel contour (floor 5 m wide at b = -2, walls to b = 1, a
// semicircular roof) drawn in the vertical plane through `at` square to
// the horizontal direction `ahead` (unit, horizontal).
Polyline arched_contour(Vec3 at, Vec3 ahead) {
  const Vec3 side = cross(Vec3{0, 0, 1}, ahead);  // a: to the left seen from behind
  Polyline p{"arch", "tunnel", {}, true};
  auto put = [&](double a, double b) { p.points.push_back(at + a * side + Vec3{0, 0, b}); };
  put(-2.5, -2);
  put(2.5, -2);
  for (int k = 0; k <= 12; ++k) {
    const double t = M_PI * k / 12;
    put(2.5 * std::cos(t), 1 + 2.5 * std::sin(t));
  }
  return p;
}

// A helical ramp: radius 40 m, one turn, grade 10 %.
Polyline spiral(Vec3 offset = {}) {
  Polyline p{"spiral", "", {}, false};
  for (int k = 0; k <= 72; ++k) {
    const double t = 2 * M_PI * k / 72;
    p.points.push_back(offset + Vec3{40 * std::cos(t), 40 * std::sin(t), 0.1 * 40 * t});
  }
  return p;
}

}  // namespace

TEST_CASE("a square prism has exactly the prism's lateral area and volume", "[extrusion]") {
  SilentProgress progress;
  ParamValues p = size(1.0);
  p.set("distance", 10.0);
  const TriangleSurface s = ExtrusionMesher().mesh({square(4)}, p, progress);
  REQUIRE(test::indices_valid(s));
  CHECK_FALSE(test::has_degenerate_triangle(s));
  // Flat faces: both are exact up to rounding.
  CHECK(test::area(s) == Approx(4 * 4 * 10).epsilon(1e-12));
  CHECK(tube_volume(s, {0, 0, 0}, {0, 0, 1}) == Approx(160).epsilon(1e-12));
  CHECK(test::max_aspect_ratio(s) <= 3.0);
  CHECK(test::open_edge_count(s) == 2 * 16);  // two open ends of 16 segments
}

TEST_CASE("an extruded circle approximates the cylinder", "[extrusion]") {
  SilentProgress progress;
  ParamValues p = size(1.0);
  p.set("distance", -12.0);  // negative: along the reversed normal
  const TriangleSurface s = ExtrusionMesher().mesh({circle(3, 128)}, p, progress);
  const double exact = M_PI * 9 * 12;
  const double v = tube_volume(s, {0, 0, 0}, {0, 0, 1});
  // About 19 chords of 1 m on a 3 m radius: an inscribed 19-gon has
  // (2 pi^2 / 3) / 19^2 = 1.8 % less area than the circle; allow 2.5 %.
  CHECK(v < exact);
  CHECK(v > 0.975 * exact);
  double zmin = 0;
  for (const Vec3& q : s.vertices) zmin = std::min(zmin, q.z);
  CHECK(zmin == Approx(-12).margin(1e-9));
  CHECK(test::max_aspect_ratio(s) <= 3.0);
}

TEST_CASE("clockwise contours still face outward", "[extrusion]") {
  SilentProgress progress;
  Polyline cw = square(4);
  std::reverse(cw.points.begin(), cw.points.end());
  const TriangleSurface s = ExtrusionMesher().mesh({cw}, size(1.0), progress);
  // Outward normals give positive tube volume for either input direction.
  CHECK(tube_volume(s, {0, 0, 0}, {0, 0, 1}) == Approx(160).epsilon(1e-12));
}

TEST_CASE("a spiral ramp keeps its floor down and its triangles shapely", "[extrusion]") {
  SilentProgress progress;
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{1e6, 2e6, 1e3}}) {
    CAPTURE(offset.x);
    const Polyline path = spiral(offset);
    const Polyline contour = arched_contour(path.points[0], {0, 1, 0});
    const TriangleSurface s = ExtrusionMesher().mesh({contour, path}, size(1.0), progress);
    REQUIRE(test::indices_valid(s));
    CHECK_FALSE(test::has_degenerate_triangle(s));
    CHECK(test::max_aspect_ratio(s) <= 3.0);
    // Floor: triangles whose normal is within 60 degrees of down. With no
    // roll the floor tilts only with the grade, steepest on the inside of
    // the curve: atan(0.1 * 40 / 37.5) = 6.09 deg, plus 0.5 deg for the
    // mitred sections at the 5-degree kinks of the polygonal path. Any roll
    // would also tilt the floor line of a station, which stays level.
    int floor = 0;
    for (const auto& t : s.triangles) {
      const Vec3 n = test::normal_of(s, t);
      if (n.z < -0.5) {
        ++floor;
        CHECK(std::acos(-n.z) * 180 / M_PI <= 6.6);
        // One edge of every floor triangle is the floor line of a station.
        bool level_edge = false;
        for (int k = 0; k < 3; ++k) {
          const Vec3 e = s.vertices[t[(k + 1) % 3]] - s.vertices[t[k]];
          level_edge = level_edge || std::abs(e.z) <= 1e-6 * norm(e);
        }
        CHECK(level_edge);
      }
    }
    // Rings of m nodes at S stations: V = m S, T = 2 m (S - 1); the floor
    // has 5 segments of 1 m, so 2 * 5 triangles per station interval.
    const std::size_t m = s.vertices.size() - s.triangles.size() / 2;
    CHECK(floor == static_cast<int>(2 * 5 * (s.triangles.size() / (2 * m))));
  }
}

TEST_CASE("results do not depend on a large coordinate offset", "[extrusion]") {
  SilentProgress progress;
  const Vec3 d{1e6, -3e6, 2e3};
  const Polyline path = spiral();
  const Polyline contour = arched_contour(path.points[0], {0, 1, 0});
  const TriangleSurface near = ExtrusionMesher().mesh({contour, path}, size(1.0), progress);
  const TriangleSurface far =
      ExtrusionMesher().mesh({test::shifted(contour, d), test::shifted(path, d)}, size(1.0), progress);
  REQUIRE(near.vertices.size() == far.vertices.size());
  REQUIRE(near.triangles == far.triangles);
  double worst = 0;
  for (std::size_t i = 0; i < near.vertices.size(); ++i) {
    worst = std::max(worst, norm(far.vertices[i] - d - near.vertices[i]));
  }
  // Doubles near 3e6 m resolve about 5e-10 m; a micrometre is generous.
  CHECK(worst < 1e-6);
}

TEST_CASE("the same input gives the same mesh", "[extrusion]") {
  SilentProgress progress;
  const Polyline path = spiral();
  const Polyline contour = arched_contour(path.points[0], {0, 1, 0});
  const TriangleSurface a = ExtrusionMesher().mesh({contour, path}, size(1.5), progress);
  const TriangleSurface b = ExtrusionMesher().mesh({contour, path}, size(1.5), progress);
  CHECK(a.triangles == b.triangles);
  CHECK(a.vertices.size() == b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) CHECK(a.vertices[i] == b.vertices[i]);
}

TEST_CASE("a vertical shaft from a contour drawn in plan", "[extrusion]") {
  SilentProgress progress;
  const Polyline path{"shaft", "", {{0, 0, 0}, {0, 0, -30}}, false};
  const TriangleSurface s = ExtrusionMesher().mesh({circle(2, 64), path}, size(1.0), progress);
  CHECK(tube_volume(s, {0, 0, 0}, {0, 0, 1}) > 0.95 * M_PI * 4 * 30);
  CHECK(test::max_aspect_ratio(s) <= 3.0);
  for (const Vec3& v : s.vertices) CHECK(std::isfinite(v.x + v.y + v.z));
}

TEST_CASE("a bend keeps the tunnel's width (mitred sections)", "[extrusion]") {
  SilentProgress progress;
  // A 90-degree bend in plan; the section at the corner lies in the
  // bisecting plane and is widened by 1/cos(45 deg).
  const Polyline path{"bend", "", {{0, 0, 0}, {20, 0, 0}, {20, 20, 0}}, false};
  const Polyline contour = arched_contour({0, 0, 0}, {1, 0, 0});
  ParamValues p = size(1.0);
  const TriangleSurface s = ExtrusionMesher().mesh({contour, path}, p, progress);
  // Wall nodes (between floor and springline) lie 2.5 m from the centre
  // line of a leg; unmitred, the corner section would be only 1.77 m wide
  // each side.
  int walls = 0;
  for (const Vec3& v : s.vertices) {
    if (v.z <= -2 + 1e-9 || v.z >= 1 - 1e-9) continue;
    ++walls;
    const double to_first = std::abs(v.y), to_second = std::abs(v.x - 20);
    CHECK(std::min(std::abs(to_first - 2.5), std::abs(to_second - 2.5)) < 1e-9);
  }
  CHECK(walls > 0);

}

TEST_CASE("bad input gives adit::Error naming the polyline", "[extrusion]") {
  SilentProgress progress;
  ExtrusionMesher m;
  Polyline nan = square(2);
  nan.points[2].y = std::nan("");
  CHECK_THROWS_WITH(m.mesh({nan}, size(1), progress), Catch::Contains("'square'"));
  CHECK_THROWS_AS(m.mesh({}, size(1), progress), Error);
  Polyline dot{"dot", "", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, true};
  CHECK_THROWS_WITH(m.mesh({dot}, size(1), progress), Catch::Contains("'dot'"));
  Polyline closed_path{"loop", "", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true};
  CHECK_THROWS_WITH(m.mesh({square(2), closed_path}, size(1), progress), Catch::Contains("'loop'"));
  Polyline back{"back", "", {{0, 0, 0}, {0, 0, 10}, {0, 0, 0.5}}, false};
  CHECK_THROWS_AS(m.mesh({square(2), back}, size(1), progress), Error);
  CHECK_THROWS_AS(m.mesh({square(2)}, size(1e-6), progress), Error);  // far too many triangles
}
