#include "arcs.h"
#include "dxf_test_util.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {


// Circle through three points in the x-y plane (circumcentre formula).
Vec3 circumcentre(Vec3 a, Vec3 b, Vec3 c) {
  const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y, c2 = c.x * c.x + c.y * c.y;
  return {(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
          (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d, a.z};
}

// The arc's middle point from the bulge definition: the sagitta |b| c / 2,
// on the right of the chord for a counter-clockwise (b > 0) arc.
Vec3 arc_middle(Vec3 p0, Vec3 p1, double bulge) {
  const double dx = p1.x - p0.x, dy = p1.y - p0.y, c = std::hypot(dx, dy);
  const double s = bulge * c / 2;
  return {(p0.x + p1.x) / 2 + s * dy / c, (p0.y + p1.y) / 2 - s * dx / c, p0.z};
}

}  // namespace

TEST_CASE("closed LWPOLYLINE with bulges: arc points lie on the exact circles, chords within tolerance") {
  const auto rs = records("gdal__closed_polyline_with_bulge.dxf");
  const Record* lw = nullptr;
  for (const Record& r : rs)
    if (r.type == "LWPOLYLINE") lw = &r;
  REQUIRE(lw != nullptr);
  // vertices and the bulge of each (42 follows the 10/20 of its vertex)
  std::vector<Vec3> vertices;
  std::vector<double> bulges;
  for (const auto& [code, value] : lw->pairs) {
    if (code == 10) vertices.push_back({std::stod(value), 0, 0}), bulges.push_back(0);
    if (code == 20) vertices.back().y = std::stod(value);
    if (code == 42) bulges.back() = std::stod(value);
  }
  REQUIRE(vertices.size() == 8);
  const double tolerance = 0.01;
  DxfReadOptions options;
  options.chord_tolerance_m = tolerance;
  auto data = read("gdal__closed_polyline_with_bulge.dxf", options);
  REQUIRE(data.polylines.size() == 1);
  const Polyline& p = data.polylines[0];
  CHECK(p.closed);
  // Coordinates are about 4e7 m: rounding is ~1e-8 m, so points are on the
  // circle to 1e-6 m.
  std::size_t at = 0, arcs = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    REQUIRE(p.points.at(at) == vertices[i]);  // vertices are kept exactly
    const Vec3 next = vertices[(i + 1) % vertices.size()];
    std::size_t end = at + 1;
    while (end < p.points.size() && !(p.points[end] == next)) ++end;
    if (i + 1 == vertices.size()) REQUIRE(end == p.points.size());  // the closing segment runs back to point 0
    const Vec3 end_point = end < p.points.size() ? p.points[end] : p.points[0];
    if (bulges[i] == 0) {
      CHECK(end == at + 1);
    } else {
      ++arcs;
      // in coordinates relative to the segment start: the circumcentre
      // formula squares coordinates and would lose every digit at 4e7 m
      const Vec3 o = vertices[i];
      const Vec3 centre = o + circumcentre({0, 0, 0}, arc_middle({0, 0, 0}, next - o, bulges[i]), next - o);
      const double radius = distance(centre, vertices[i]);
      CHECK(end > at + 2);
      for (std::size_t k = at; k <= end; ++k) {
        const Vec3 q = k < p.points.size() ? p.points[k] : p.points[0];
        CHECK(distance(q, centre) == Approx(radius).margin(1e-6));
      }
      for (std::size_t k = at; k < end; ++k) {
        const Vec3 a = p.points[k], b = k + 1 < p.points.size() ? p.points[k + 1] : p.points[0];
        const double half = distance(a, b) / 2;
        const double sagitta = radius - std::sqrt(radius * radius - half * half);
        CHECK(sagitta <= tolerance + 1e-6);
        CHECK(sagitta >= 0.25 * tolerance);  // not needlessly dense
      }
      (void)end_point;
    }
    at = end;
  }
  CHECK(arcs == 3);
}

TEST_CASE("a bulge of 1 is a half circle on the right of the chord") {
  ArcSampling sampling;
  sampling.tolerance = 1e-3;
  auto points = bulge_points({0, 0, 0}, {2, 0, 0}, 1.0, sampling);
  REQUIRE(points.size() > 10);
  for (const Vec3& q : points) {
    CHECK(distance(q, {1, 0, 0}) == Approx(1.0).epsilon(1e-14));
    CHECK(q.y < 0);
  }
  auto left = bulge_points({0, 0, 0}, {2, 0, 0}, -1.0, sampling);
  for (const Vec3& q : left) CHECK(q.y > 0);
}

TEST_CASE("circles are sampled within the chord tolerance, and a cap bounds the count") {
  ArcSampling sampling;
  sampling.tolerance = 0.01;
  const double r = 10;
  auto points = arc_points({5, 5, 2}, r, 0, 360, true, sampling);
  for (std::size_t k = 0; k < points.size(); ++k) {
    CHECK(distance(points[k], {5, 5, 2}) == Approx(r).epsilon(1e-14));
    const double half = distance(points[k], points[(k + 1) % points.size()]) / 2;
    CHECK(r - std::sqrt(r * r - half * half) <= 0.01 * (1 + 1e-12));
  }
  sampling.tolerance = 1e-12;
  sampling.max_segments = 100;
  CHECK(arc_points({0, 0, 0}, 1e6, 0, 360, true, sampling).size() == 100);
  // an ARC from 350 to 10 degrees sweeps 20 degrees counter-clockwise
  sampling.tolerance = 1e-3;
  auto arc = arc_points({0, 0, 0}, 1, 350, 10, false, sampling);
  CHECK(arc.front().x == Approx(std::cos(-10 * std::acos(-1.0) / 180)));
  CHECK(arc.back().y == Approx(std::sin(10 * std::acos(-1.0) / 180)));
  for (const Vec3& q : arc) CHECK(q.x > 0.98);
}
