// ELLIPSE entities against independent truth: the ellipse equation in the
// entity's own frame, Ramanujan's perimeter, and the chord tolerance.
#include "dxf_test_util.h"
#include "ellipse.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

namespace {

const double kPi = std::acos(-1.0);


// (x/a)^2 + (y/b)^2 - 1 and the out-of-plane distance of p, in the frame
// u = major / a, v = n x u, n the unit normal: the definition, not the code.
struct EllipseResidual {
  double equation, off_plane;
};
EllipseResidual residual(Vec3 p, Vec3 centre, Vec3 major, double ratio, Vec3 normal) {
  const double a = norm(major), b = ratio * a;
  const Vec3 n = (1 / norm(normal)) * normal, u = (1 / a) * major, v = cross(n, u);
  const Vec3 d = p - centre;
  const double x = dot(d, u), y = dot(d, v);
  return {x * x / (a * a) + y * y / (b * b) - 1, dot(d, n)};
}

// Ramanujan's second approximation; for b / a >= 0.4 its relative error is
// below 1e-8 (the series remainder is about 3 h^5 / 2^17 with h <= 0.19).
double ramanujan_perimeter(double a, double b) {
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return kPi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

double polyline_length(const std::vector<Vec3>& p, bool closed) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += norm(p[i] - p[i - 1]);
  if (closed) s += norm(p.front() - p.back());
  return s;
}

// The ELLIPSE record's own numbers, read without dxflib.
struct RecordEllipse {
  Vec3 centre, major, normal;
  double ratio, start, end;
  Vec3 at(double t) const {  // the definition: centre + major cos t + ratio (n x major) sin t
    const Vec3 n = (1 / norm(normal)) * normal;
    return centre + std::cos(t) * major + std::sin(t) * (ratio * cross(n, major));
  }
};
RecordEllipse from_record(const Record& r) {
  return {{r.real(10), r.real(20), r.real(30)}, {r.real(11), r.real(21), r.real(31)},
          {r.real(210, 0), r.real(220, 0), r.real(230, 1)}, r.real(40), r.real(41), r.real(42)};
}

// Every ELLIPSE of the drawing became a polyline named after its handle,
// whose points satisfy its equation to `limit`; returns how many.
std::size_t check_points_on_ellipses(const std::string& file, const ImportedData& data, double limit) {
  std::size_t checked = 0;
  for (const Record& r : records(file)) {
    if (r.type != "ELLIPSE") continue;
    INFO(r.text(5));
    const Polyline* p = named(data, "ELLIPSE " + r.text(5));
    REQUIRE(p != nullptr);
    const RecordEllipse e = from_record(r);
    for (const Vec3& q : p->points) {
      const EllipseResidual d = residual(q, e.centre, e.major, e.ratio, e.normal);
      CHECK(std::abs(d.equation) < limit);
      CHECK(std::abs(d.off_plane) < limit);
    }
    ++checked;
  }
  return checked;
}

}  // namespace

TEST_CASE("ellipse points satisfy the ellipse equation and chords stay within the tolerance") {
  // a = 5, b = 2 in a tilted plane at a mine-scale offset.
  EllipseGeometry e;
  e.centre = {478123.5, 6772001.25, -812.0};
  e.normal = {1, 2, 2};
  e.major = {4, 0, -2};  // perpendicular to the normal
  e.major = (5 / norm(e.major)) * e.major;
  e.ratio = 0.4;
  e.full = true;
  REQUIRE(ellipse_problem(e).empty());
  ArcSampling sampling;
  sampling.tolerance = 1e-3;
  const auto points = ellipse_points(e, sampling);
  REQUIRE(points.size() >= 4);
  // Rounding at 7e6 m is ~1e-9 m; relative to a = 5 m, 1e-8 is ample.
  for (const Vec3& p : points) {
    const EllipseResidual r = residual(p, e.centre, e.major, e.ratio, e.normal);
    CHECK(std::abs(r.equation) < 1e-8);
    CHECK(std::abs(r.off_plane) < 1e-8);
  }
  // Largest chord-to-curve distance, from 64 true points along each chord's
  // parameter interval (uniform steps: point k sits at t = 2 pi k / n).
  const std::size_t n = points.size();
  const Vec3 n_unit = (1 / norm(e.normal)) * e.normal;
  const Vec3 minor = (2.0 / norm(cross(n_unit, e.major))) * cross(n_unit, e.major);
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = points[k], b = points[(k + 1) % n];
    for (int q = 1; q < 64; ++q) {
      const double t = 2 * kPi * (k + q / 64.0) / n;
      const Vec3 c = e.centre + std::cos(t) * e.major + std::sin(t) * minor;
      const Vec3 ab = b - a;
      const double s = std::clamp(dot(c - a, ab) / dot(ab, ab), 0.0, 1.0);
      worst = std::max(worst, norm(c - (a + s * ab)));
    }
  }
  CHECK(worst <= sampling.tolerance);
  CHECK(worst > 0.25 * sampling.tolerance);  // and not needlessly fine
}

TEST_CASE("an ellipse polyline's length converges to Ramanujan's perimeter") {
  EllipseGeometry e;
  e.major = {5, 0, 0};
  e.ratio = 0.4;
  e.full = true;
  const double perimeter = ramanujan_perimeter(5, 2);
  double previous_error = 1e9;
  for (double tolerance : {1e-2, 1e-4, 1e-6}) {
    ArcSampling sampling;
    sampling.tolerance = tolerance;
    sampling.max_segments = 1 << 20;
    const double error = perimeter - polyline_length(ellipse_points(e, sampling), true);
    INFO("tolerance " << tolerance << " error " << error);
    // Inscribed chords are shorter than the curve; each chord of length l
    // and sagitta s <= tolerance loses about 8 s^2 / (3 l), so the total
    // shortfall is below 8 tolerance^2 N / (3 l_min): ~ 4 tolerance here.
    CHECK(error > -1e-7);  // Ramanujan's own error
    CHECK(error < 4 * tolerance);
    CHECK(error < previous_error);
    previous_error = error;
  }
}

TEST_CASE("ELLIPSE entities from a drawing: full, partial, mirrored and vertical") {
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-3;
  const auto data = read("ellipses.dxf", options);
  CHECK(check_points_on_ellipses("ellipses.dxf", data, 1e-8) == 3);
  for (const Record& r : records("ellipses.dxf")) {
    if (r.type != "ELLIPSE") continue;
    INFO(r.text(5));
    const Polyline& p = *named(data, "ELLIPSE " + r.text(5));
    const RecordEllipse e = from_record(r);
    // Ends at the start and end parameters, turning counter-clockwise about
    // the normal (the first steps' cross product points along it).
    const bool full = r.text(5) == "E1";
    CHECK(p.closed == full);
    CHECK(norm(p.points.front() - e.at(e.start)) < 1e-9 * (1 + norm(e.centre)));
    if (!full) CHECK(norm(p.points.back() - e.at(e.end)) < 1e-9 * (1 + norm(e.centre)));
    CHECK(dot(cross(p.points[1] - e.centre, p.points[2] - e.centre), e.normal) > 0);
  }
  // The mirrored quarter: from (14, 0) towards (10, -2), i.e. clockwise seen from +z.
  const Polyline* quarter = named(data, "ELLIPSE E2");
  REQUIRE(quarter != nullptr);
  CHECK(quarter->points.back().x == Approx(10).margin(1e-12));
  CHECK(quarter->points.back().y == Approx(-2).margin(1e-12));
}

TEST_CASE("malformed ELLIPSE entities are refused naming the entity and its line") {
  auto one = [](double mx, double ratio, Vec3 n) {
    DxfText t;
    t.pair(0, "SECTION").pair(2, "ENTITIES");
    t.pair(0, "ELLIPSE").pair(5, "7E").pair(8, "L").point(10, 0, 0, 0).point(11, mx, 0, 0);
    t.point(210, n.x, n.y, n.z).pair(40, ratio).pair(41, 0.0).pair(42, 1.0);
    t.pair(0, "ENDSEC").pair(0, "EOF");
    return t.str();
  };
  CHECK_THROWS_WITH(read_text(one(0, 0.5, {0, 0, 1})),
                    "t.dxf: ELLIPSE (handle 7E, layer L) at line 5: major axis is zero or not finite");
  CHECK_THROWS_WITH(read_text(one(2, 0, {0, 0, 1})), Catch::Contains("ELLIPSE (handle 7E, layer L) at line 5: axis ratio"));
  CHECK_THROWS_WITH(read_text(one(2, -1, {0, 0, 1})), Catch::Contains("axis ratio must be in (0, 1]"));
  CHECK_THROWS_WITH(read_text(one(2, 1.5, {0, 0, 1})), Catch::Contains("axis ratio must be in (0, 1]"));
  CHECK_THROWS_WITH(read_text(one(2, 0.5, {0, 0, 0})), Catch::Contains("extrusion direction is zero"));
  CHECK_THROWS_WITH(read_text(one(2, 0.5, {1, 0, 0})), Catch::Contains("parallel to the extrusion direction"));
  CHECK(read_text(one(2, 1.0, {0, 0, 1})).polylines.size() == 1);  // ratio 1: a circular arc
}

TEST_CASE("the ellipses of a real drawing under several extrusions lie on their ellipses") {
  const auto data = read("gdal__ocs2wcs2.dxf");
  // The file's normals are unit to 1e-16 and perpendicular to the major
  // axis to ~1e-15: residuals of 1e-9 leave room for that.
  CHECK(check_points_on_ellipses("gdal__ocs2wcs2.dxf", data, 1e-9) == 4);
  for (const Polyline& p : data.polylines)
    if (p.name.rfind("ELLIPSE", 0) == 0) CHECK(p.closed);  // all four are whole ellipses
  for (const std::string& w : data.warnings) CHECK(w.find("ELLIPSE") == std::string::npos);
}

TEST_CASE("an ELLIPSE in a mirrored, scaled block insert lands on the placed ellipse") {
  // Block: centre (1, 0), semi-axes 2 (x) and 1 (y). Inserted at (10, 0)
  // with scale (-3, 3, 1): centre (7, 0), semi-axes 6 and 3, mirrored.
  DxfText t;
  t.pair(0, "SECTION").pair(2, "BLOCKS");
  t.pair(0, "BLOCK").pair(8, "0").pair(2, "EL").pair(70, "0").point(10, 0, 0, 0).pair(3, "EL");
  t.pair(0, "ELLIPSE").pair(5, "B1").pair(8, "0").point(10, 1, 0, 0).point(11, 2, 0, 0);
  t.pair(40, 0.5).pair(41, 0.0).pair(42, 6.283185307179586);
  t.pair(0, "ENDBLK").pair(8, "0").pair(0, "ENDSEC").pair(0, "SECTION").pair(2, "ENTITIES");
  t.pair(0, "INSERT").pair(8, "Placed").pair(2, "EL").point(10, 10, 0, 0).pair(41, -3.0).pair(42, 3.0);
  t.pair(0, "ENDSEC").pair(0, "EOF");
  DxfReadOptions options;
  options.chord_tolerance_m = 1e-3;
  const auto data = read_text(t.str(), options);
  REQUIRE(data.polylines.size() == 1);
  const Polyline& p = data.polylines[0];
  CHECK(p.layer == "Placed");  // layer 0 inherits the insert's
  CHECK(p.closed);
  for (const Vec3& q : p.points) {
    const EllipseResidual e = residual(q, {7, 0, 0}, {6, 0, 0}, 0.5, {0, 0, 1});
    CHECK(std::abs(e.equation) < 1e-12);
  }
  // The tolerance holds in world units: between the parameters of each
  // chord's ends, the placed ellipse stays within 1e-3 of the chord.
  double worst = 0;
  const std::size_t n = p.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = p.points[i], b = p.points[(i + 1) % n];
    const double ta = std::atan2(a.y / 3, (a.x - 7) / 6);
    double tb = std::atan2(b.y / 3, (b.x - 7) / 6);
    if (std::abs(tb - ta) > kPi) tb += tb < ta ? 2 * kPi : -2 * kPi;  // across the seam
    for (int q = 1; q < 32; ++q) {
      const double t = ta + (tb - ta) * q / 32;
      const Vec3 c{7 + 6 * std::cos(t), 3 * std::sin(t), 0};
      const Vec3 ab = b - a;
      const double s = std::clamp(dot(c - a, ab) / dot(ab, ab), 0.0, 1.0);
      worst = std::max(worst, norm(c - (a + s * ab)));
    }
  }
  CHECK(worst <= options.chord_tolerance_m);
  CHECK(worst > 0.25 * options.chord_tolerance_m);
}
