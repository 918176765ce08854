// SPLINE entities against independent truth: a degree-1 spline is its
// control polygon, a quadratic NURBS with weights 1, sqrt(2)/2, 1 is an
// exact circle arc, a one-span cubic is the Bernstein (Bezier) form.
#include "dxf_test_util.h"
#include "fit_interpolation.h"
#include "nurbs.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {


Vec3 bernstein(const std::array<Vec3, 4>& b, double u) {
  const double v = 1 - u;
  return (v * v * v) * b[0] + (3 * u * v * v) * b[1] + (3 * u * u * v) * b[2] + (u * u * u) * b[3];
}

double distance_to_polyline(Vec3 c, const std::vector<Vec3>& p) {
  double best = 1e300;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec3 ab = p[i] - p[i - 1];
    const double s = std::clamp(dot(c - p[i - 1], ab) / dot(ab, ab), 0.0, 1.0);
    best = std::min(best, norm(c - (p[i - 1] + s * ab)));
  }
  return best;
}

std::string one_spline(int degree, const std::vector<double>& knots, int control_points,
                       const std::vector<double>& weights = {}) {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "SPLINE").pair(5, "5B").pair(8, "L").pair(70, "8").pair(71, std::to_string(degree));
  t.pair(72, std::to_string(knots.size())).pair(73, std::to_string(control_points)).pair(74, "0");
  for (double k : knots) t.pair(40, k);
  for (double w : weights) t.pair(41, w);
  for (int i = 0; i < control_points; ++i) t.point(10, i, i % 2, 0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  return t.str();
}

}  // namespace

TEST_CASE("a degree-1 spline is its control polygon") {
  const auto data = read("splines.dxf");
  const Polyline* p = named(data, "SPLINE S1");
  REQUIRE(p != nullptr);
  const std::vector<Vec3> control{{0, 0, 0}, {2, 1, 0}, {4, -1, 0.5}, {6, 0, 1}};
  CHECK(p->points == control);
  CHECK_FALSE(p->closed);
}

TEST_CASE("a quadratic NURBS with weights 1, sqrt(2)/2, 1 reproduces circle arcs exactly") {
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-4;
  const auto data = read("splines.dxf", options);
  const Polyline* quarter = named(data, "SPLINE S2");
  REQUIRE(quarter != nullptr);
  REQUIRE(quarter->points.size() > 10);
  for (const Vec3& q : quarter->points) CHECK(std::abs(norm(q) - 3) < 1e-9 * 3);
  CHECK(quarter->points.front() == Vec3{3, 0, 0});
  CHECK(norm(quarter->points.back() - Vec3{0, 3, 0}) < 1e-15);
  // The sagitta of the largest step stays within the tolerance: r (1 - cos(step / 2)).
  double largest_step = 0;
  for (std::size_t i = 1; i < quarter->points.size(); ++i)
    largest_step = std::max(largest_step, norm(quarter->points[i] - quarter->points[i - 1]));
  const double half_angle = std::asin(largest_step / 6);
  CHECK(3 * (1 - std::cos(half_angle)) <= options.chord_tolerance_m);

  // The 9-point full circle, flagged closed: one closed polyline on radius 2.
  const Polyline* circle = named(data, "SPLINE S3");
  REQUIRE(circle != nullptr);
  CHECK(circle->closed);
  for (const Vec3& q : circle->points) CHECK(std::abs(norm(q - Vec3{100, 0, 0}) - 2) < 1e-9 * 2);
  CHECK_FALSE(circle->points.front() == circle->points.back());  // the closing point is not repeated
}

TEST_CASE("a cubic Bezier spline matches the Bernstein form") {
  const std::array<Vec3, 4> b{Vec3{0, 20, 0}, Vec3{1, 24, 0}, Vec3{5, 24, 2}, Vec3{6, 20, 0}};
  NurbsCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  c.control.assign(b.begin(), b.end());
  REQUIRE(nurbs_problem(c).empty());
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    CHECK(norm(nurbs_point(c, u) - bernstein(b, u)) < 1e-13);
  }
  // Through the drawing: every point is on the curve, and the curve is
  // within the tolerance of the polyline (sampled at 2000 parameters).
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-3;
  const auto data = read("splines.dxf", options);
  const Polyline* p = named(data, "SPLINE S4");
  REQUIRE(p != nullptr);
  CHECK(p->points.front() == b[0]);
  CHECK(p->points.back() == b[3]);
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) worst = std::max(worst, distance_to_polyline(bernstein(b, i / 2000.0), p->points));
  CHECK(worst <= options.chord_tolerance_m);
  // A translated copy (mine coordinates) samples the same way.
  NurbsCurve far = c;
  for (Vec3& q : far.control) q = q + Vec3{478000, 6772000, -900};
  ArcSampling sampling;
  sampling.tolerance = 1e-3;
  const auto near_points = nurbs_points(c, sampling, 100000), far_points = nurbs_points(far, sampling, 100000);
  CHECK(near_points.size() == far_points.size());
}

TEST_CASE("a rational quadratic has the same points at any uniform weight scale") {
  // Scaling every weight by one factor leaves a NURBS curve unchanged.
  NurbsCurve c;
  c.degree = 2;
  c.knots = {0, 0, 0, 0.5, 1, 1, 1};
  c.control = {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 0}};
  c.weights = {1, 0.5, 2, 1};
  NurbsCurve scaled = c;
  for (double& w : scaled.weights) w *= 7;
  for (int i = 0; i <= 20; ++i)
    CHECK(norm(nurbs_point(c, i / 20.0) - nurbs_point(scaled, i / 20.0)) < 1e-14);
}

TEST_CASE("malformed SPLINE entities are refused naming the entity and its line") {
  const std::string where = "t.dxf: SPLINE (handle 5B, layer L) at line 5: ";
  CHECK_THROWS_WITH(read_text(one_spline(3, {0, 0, 0, 0, 1, 1, 1}, 4)),
                    where + "7 knots, but 4 control points of degree 3 need 8");
  CHECK_THROWS_WITH(read_text(one_spline(2, {0, 0, 0, 2, 1, 1, 1}, 4)),
                    where + "knots decrease at knot 5 (knots must be non-decreasing)");
  CHECK_THROWS_WITH(read_text(one_spline(2, {0, 0, 0, 0, 0, 0, 0}, 4)),
                    where + "the knots leave the curve no parameter range");
  CHECK_THROWS_WITH(read_text(one_spline(0, {0, 1, 2, 3}, 4)), Catch::Contains(where + "degree 0 is not between 1"));
  CHECK_THROWS_WITH(read_text(one_spline(99, {0, 1, 2, 3}, 4)), Catch::Contains("degree 99 is not between 1"));
  CHECK_THROWS_WITH(read_text(one_spline(-3, {0, 1, 2, 3}, 4)), Catch::Contains("degree -3 is not between 1"));
  CHECK_THROWS_WITH(read_text(one_spline(3, {0, 0, 1, 1}, 2)), Catch::Contains("too few for degree 3"));
  CHECK_THROWS_WITH(read_text(one_spline(2, {0, 0, 0, 1, 1, 1}, 3, {1, -1, 1})),
                    Catch::Contains("weight 2 is not a positive number"));
  // Declared counts far beyond what the file holds are refused before dxflib allocates them.
  for (int code : {72, 73, 74}) {
    DxfText t;
    t.pair(0, "SECTION").pair(2, "ENTITIES").pair(0, "SPLINE").pair(8, "L").pair(71, "3");
    t.pair(code, "2000000000").pair(0, "ENDSEC").pair(0, "EOF");
    CHECK_THROWS_WITH(read_text(t.str()), Catch::Contains("SPLINE declares 2000000000"));
  }
}

TEST_CASE("a spline that would need too many points is refused, not sampled forever") {
  NurbsCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  c.control = {{0, 0, 0}, {1e6, 1e6, 0}, {2e6, -1e6, 0}, {3e6, 0, 0}};
  ArcSampling sampling;
  sampling.tolerance = 1e-9;
  sampling.max_segments = 1 << 20;
  CHECK_THROWS_WITH(nurbs_points(c, sampling, 5000), Catch::Contains("more than 5000 points"));
  sampling.max_segments = 1024;  // the per-span cap stops refinement
  CHECK(nurbs_points(c, sampling, 100000).size() <= 1025);
}

TEST_CASE("the splines of a real drawing pass through their fit points") {
  // AutoCAD writes a fitted spline's control points and knots together with
  // the fit points it was drawn through: the evaluated curve must meet them.
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-4;
  const auto data = read("gdal__ocs2wcs2.dxf", options);
  const auto rs = records("gdal__ocs2wcs2.dxf");
  std::size_t checked = 0;
  for (const Record& r : rs) {
    if (r.type != "SPLINE") continue;
    const std::string handle = r.text(5);
    INFO(handle);
    // A spline whose end meets an ARC is joined into that ARC's chain, so
    // look in the polyline named after it or, failing that, in every chain.
    std::vector<const Polyline*> candidates;
    for (const Polyline& q : data.polylines)
      if (q.name == "SPLINE " + handle) candidates = {&q};
    if (candidates.empty())
      for (const Polyline& q : data.polylines)
        if (q.name.find(" chain") != std::string::npos) candidates.push_back(&q);
    REQUIRE_FALSE(candidates.empty());
    const auto x = r.reals(11), y = r.reals(21), z = r.reals(31);
    REQUIRE(x.size() == 3);
    for (std::size_t i = 0; i < x.size(); ++i) {
      double best = 1e300;
      for (const Polyline* q : candidates) best = std::min(best, distance_to_polyline({x[i], y[i], z[i]}, q->points));
      CHECK(best <= options.chord_tolerance_m);
    }
    ++checked;
  }
  CHECK(checked == 8);
  for (const std::string& w : data.warnings) CHECK(w.find("SPLINE") == std::string::npos);
}

TEST_CASE("a closed spline listing its control points once is wrapped into a periodic curve") {
  // Uniform periodic cubic B-spline on a square: at each knot the curve is
  // (P[i-1] + 4 P[i] + P[i+1]) / 6, and it closes on itself.
  const std::vector<Vec3> square{{0, 0, 0}, {6, 0, 0}, {6, 6, 0}, {0, 6, 0}};
  DxfText t;
  t.pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "SPLINE").pair(5, "C1").pair(8, "L").pair(70, "11").pair(71, "3");
  t.pair(72, "11").pair(73, "4").pair(74, "0");
  for (int k = 0; k <= 10; ++k) t.pair(40, double(k));
  for (const Vec3& q : square) t.point(10, q.x, q.y, q.z);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  const auto data = read_text(t.str());
  const Polyline* p = named(data, "SPLINE C1");
  REQUIRE(p != nullptr);
  CHECK(p->closed);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 expected = (1.0 / 6) * (square[(i + 3) % 4] + 4.0 * square[i] + square[(i + 1) % 4]);
    double best = 1e300;
    for (const Vec3& q : p->points) best = std::min(best, norm(q - expected));
    CHECK(best < 1e-12);
  }
}

// [SECTION] Splines given by fit points only

namespace {
// Tangents (12/22/32 at the start, 13/23/33 at the end) are written when
// not zero.
std::string fit_only_spline(const std::vector<Vec3>& fit, int degree = 3, Vec3 start_tangent = {},
                            Vec3 end_tangent = {}) {
  DxfText t;
  t.pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "SPLINE").pair(5, "F1").pair(8, "L").pair(70, "8").pair(71, std::to_string(degree));
  t.pair(72, "0").pair(73, "0").pair(74, std::to_string(fit.size()));
  if (dot(start_tangent, start_tangent) > 0) t.point(12, start_tangent.x, start_tangent.y, start_tangent.z);
  if (dot(end_tangent, end_tangent) > 0) t.point(13, end_tangent.x, end_tangent.y, end_tangent.z);
  for (const Vec3& q : fit) t.point(11, q.x, q.y, q.z);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  return t.str();
}
}  // namespace

TEST_CASE("a spline given by fit points only passes through every one of them") {
  // Points on a half circle of radius 10 at a mine-scale offset, unevenly spaced.
  const Vec3 centre{478000, 6772000, -700};
  std::vector<Vec3> fit;
  for (double a : {0.0, 0.15, 0.4, 0.6, 0.9, 1.2, 1.5, 1.9, 2.2, 2.5, 2.8, 3.14159265358979})
    fit.push_back(centre + Vec3{10 * std::cos(a), 10 * std::sin(a), 0});
  const NurbsCurve c = interpolate_fit_points(fit, 3);
  REQUIRE(nurbs_problem(c).empty());
  // At the chord-length parameters (the method's definition) it is each fit
  // point, to a few ulps of 7e6 m coordinates (one ulp is 9e-10 m).
  std::vector<double> u{0};
  for (std::size_t k = 1; k < fit.size(); ++k) u.push_back(u.back() + norm(fit[k] - fit[k - 1]));
  for (std::size_t k = 0; k < fit.size(); ++k) CHECK(norm(nurbs_point(c, u[k] / u.back()) - fit[k]) < 5e-9);
  // Through the drawing: the fit points are on the polyline within the
  // tolerance, and the curve stays near the circle between them: a cubic
  // spline interpolant errs by about 5/384 h^4 max|f|, with |f| =
  // 1 / r^3 for a circle, i.e. 3.3e-3 m for the largest step h = 4 m, r = 10 m.
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-4;
  const auto data = read_text(fit_only_spline(fit), options);
  const Polyline* p = named(data, "SPLINE F1");
  REQUIRE(p != nullptr);
  for (const Vec3& q : fit) CHECK(distance_to_polyline(q, p->points) <= options.chord_tolerance_m);
  for (const Vec3& q : p->points) CHECK(std::abs(norm(q - centre) - 10) < 3.3e-3);
  bool warned = false;
  for (const std::string& w : data.warnings) warned = warned || w.find("interpolated through its 12 fit points") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("fit points on a line give the line, repeated or too few fit points are refused") {
  const std::vector<Vec3> line{{0, 0, 0}, {1, 2, 3}, {3, 6, 9}, {4, 8, 12}, {7, 14, 21}};
  const auto data = read_text(fit_only_spline(line));
  const Polyline* p = named(data, "SPLINE F1");
  REQUIRE(p != nullptr);
  for (const Vec3& q : p->points) CHECK(norm(cross(q, Vec3{1, 2, 3})) < 1e-12);
  CHECK(p->points.front() == line.front());
  CHECK(norm(p->points.back() - line.back()) < 1e-12);
  CHECK_THROWS_WITH(read_text(fit_only_spline({{0, 0, 0}})), Catch::Contains("SPLINE (handle F1, layer L) at line 5: fit points must be at least 2"));
  CHECK_THROWS_WITH(read_text(fit_only_spline({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}})), Catch::Contains("no point repeating"));
  CHECK_THROWS_WITH(read_text(fit_only_spline(line, 12)), Catch::Contains("degree 12 of a spline through fit points"));
  // Two points: a straight segment whatever the degree.
  const auto two = read_text(fit_only_spline({{0, 0, 0}, {5, 0, 0}}));
  REQUIRE(named(two, "SPLINE F1") != nullptr);
  CHECK(named(two, "SPLINE F1")->points == std::vector<Vec3>{{0, 0, 0}, {5, 0, 0}});
}

TEST_CASE("end tangents of a fit-point spline set its direction at both ends") {
  // A quarter circle of radius 10 at a mine-scale offset, its exact
  // tangents at the ends: (0, 1, 0) at angle 0, (-1, 0, 0) at 90 degrees.
  const Vec3 centre{478000, 6772000, -700};
  std::vector<Vec3> fit;
  for (double a : {0.0, 0.3, 0.7, 1.1, 1.5707963267948966})
    fit.push_back(centre + Vec3{10 * std::cos(a), 10 * std::sin(a), 0});
  const Vec3 t0{0, 1, 0}, t1{-1, 0, 0};
  auto start_direction = [](const NurbsCurve& c) {
    const Vec3 d = nurbs_point(c, 1e-6) - nurbs_point(c, 0);
    return (1.0 / norm(d)) * d;
  };
  auto end_direction = [](const NurbsCurve& c) {
    const Vec3 d = nurbs_point(c, 1) - nurbs_point(c, 1 - 1e-6);
    return (1.0 / norm(d)) * d;
  };
  auto radial_error = [&](const NurbsCurve& c) {
    double worst = 0;
    for (int i = 0; i <= 400; ++i) worst = std::max(worst, std::abs(norm(nurbs_point(c, i / 400.0) - centre) - 10));
    return worst;
  };
  const NurbsCurve with = interpolate_fit_points(fit, 3, 2.0 * t0, 0.5 * t1);  // lengths do not matter
  const NurbsCurve without = interpolate_fit_points(fit, 3);
  REQUIRE(nurbs_problem(with).empty());
  CHECK(with.control.size() == fit.size() + 2);
  // Still through every fit point at its chord-length parameter.
  std::vector<double> u{0};
  for (std::size_t k = 1; k < fit.size(); ++k) u.push_back(u.back() + norm(fit[k] - fit[k - 1]));
  for (std::size_t k = 0; k < fit.size(); ++k) CHECK(norm(nurbs_point(with, u[k] / u.back()) - fit[k]) < 5e-9);
  // Along the tangents at the ends (1e-6 of a parameter step: the
  // curvature turns the secant by about 1e-5 rad, so 1e-8 in the cosine).
  CHECK(dot(start_direction(with), t0) > 1 - 1e-8);
  CHECK(dot(end_direction(with), t1) > 1 - 1e-8);
  // Without them the ends point elsewhere, and the curve strays further
  // from the circle it samples.
  CHECK(dot(start_direction(without), t0) < 1 - 1e-5);  // 7 mrad off here
  CHECK(radial_error(with) < radial_error(without));
  CHECK(radial_error(with) < 0.02);

  // One tangent only: that end follows it.
  const NurbsCurve start_only = interpolate_fit_points(fit, 3, t0, {});
  CHECK(start_only.control.size() == fit.size() + 1);
  CHECK(dot(start_direction(start_only), t0) > 1 - 1e-8);
  const NurbsCurve end_only = interpolate_fit_points(fit, 3, {}, t1);
  CHECK(dot(end_direction(end_only), t1) > 1 - 1e-8);
  // Two fit points with both tangents: a cubic Hermite arc, not the chord.
  const NurbsCurve hermite = interpolate_fit_points({fit.front(), fit.back()}, 3, t0, t1);
  CHECK(hermite.control.size() == 4);
  CHECK(dot(start_direction(hermite), t0) > 1 - 1e-8);
  CHECK(norm(nurbs_point(hermite, 0.5) - (centre + Vec3{7.07, 7.07, 0})) < 0.6);
  // Degree 1 has no tangents to set: the polyline through the points.
  CHECK(interpolate_fit_points(fit, 1, t0, t1).control == fit);

  // Through the reader: the drawing's tangent codes are used.
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-4;
  const auto data = read_text(fit_only_spline(fit, 3, t0, t1), options);
  const Polyline* p = named(data, "SPLINE F1");
  REQUIRE(p != nullptr);
  const Vec3 first = p->points[1] - p->points[0];
  CHECK(dot((1.0 / norm(first)) * first, t0) > 0.999);
  for (const Vec3& q : p->points) CHECK(std::abs(norm(q - centre) - 10) < 0.02);
}
