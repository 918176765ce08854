// Linear interpolation on TetGen's Delaunay tetrahedralization: the
// tetrahedra fill the hull, data and linear fields are reproduced inside it,
// the nearest value outside, accuracy on Franke's function, coplanar and
// coinciding points refused.
#include "delaunay_linear.h"
#include "interpolation_samples.h"
#include "tetrahedralization.h"

#include <catch2/catch.hpp>

using namespace adit;
using adit::delaunay_linear::DelaunayLinear;

namespace {

std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values) {
  SilentProgress progress;
  return DelaunayLinear().fit(points, values, {}, progress);
}

double volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return std::abs(dot(b - a, cross(c - a, d - a))) / 6.0;
}

}  // namespace

TEST_CASE("TetGen's tetrahedra of a cube's corners and centre fill the cube, every point a vertex") {
  std::vector<Vec3> points = test::lattice(2, 0.0, 2.0);
  points.push_back({1, 1, 1});
  const auto mesh = delaunay_linear::delaunay_tetrahedralization(points, "test");
  double total = 0;
  std::vector<int> used(points.size(), 0);
  for (const auto& t : mesh.tetrahedra) {
    total += volume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    for (int v : t) used[v] = 1;
  }
  CHECK(total == Approx(8.0).epsilon(1e-12));
  CHECK(std::count(used.begin(), used.end(), 1) == static_cast<long>(points.size()));
}

TEST_CASE("Delaunay-linear reproduces its data and linear fields inside the hull, also at mine coordinates") {
  const Vec3 offset{450000, 6800000, -700};
  for (const Vec3 at : {Vec3{}, offset}) {
    INFO("offset " << at.y);
    std::vector<Vec3> points = test::lattice(2, 0.0, 1.0, at);  // the corners: the hull is the unit cube
    const std::vector<Vec3> inside = test::scattered_points(400, at);
    points.insert(points.end(), inside.begin(), inside.end());
    const auto s = fit(points, test::sampled(points, test::franke3d, at));
    CHECK(test::max_error(*s, points, test::franke3d, at) < 1e-12);
    const auto linear = fit(points, test::sampled(points, test::linear_field, at));
    CHECK(test::max_error(*linear, test::lattice(9, 0.0, 1.0, at), test::linear_field, at) < 1e-9);
  }
}

TEST_CASE("outside the hull Delaunay-linear gives the nearest data point's value") {
  std::vector<Vec3> points = test::lattice(2, 0.0, 1.0);
  points.push_back({0.5, 0.5, 0.5});
  std::vector<double> values(points.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i);
  const auto s = fit(points, values);
  CHECK(s->value({-3, -3, -3}) == 0.0);  // corner (0,0,0) is point 0
  CHECK(s->value({1.2, 1.3, 1.1}) == 7.0);  // corner (1,1,1)
  CHECK(std::isfinite(s->value({100, -50, 7})));
}

TEST_CASE("Delaunay-linear approximates Franke's 3D function") {
  std::vector<Vec3> points = test::lattice(2, 0.0, 1.0);
  const std::vector<Vec3> inside = test::scattered_points(4000);
  points.insert(points.end(), inside.begin(), inside.end());
  // Measured 6.5e-3 RMS (values range about 1.2): second order in the
  // spacing, coarser than the smooth methods; tolerance twice that.
  CHECK(test::rms_error(*fit(points, test::sampled(points, test::franke3d)), test::lattice(10, 0.1, 0.9),
                        test::franke3d) < 1.3e-2);
}

TEST_CASE("Delaunay-linear refuses coplanar points, coinciding points and fewer than 4") {
  std::vector<Vec3> flat;
  for (int i = 0; i < 20; ++i) flat.push_back({std::cos(i * 0.7) * i, std::sin(i * 0.7) * i, 5.0});
  CHECK_THROWS_WITH(fit(flat, std::vector<double>(flat.size(), 1.0)), Catch::Contains("coplanar"));
  std::vector<Vec3> points = test::scattered_points(100);
  points[60] = points[59];
  CHECK_THROWS_WITH(fit(points, test::sampled(points, test::franke3d)), Catch::Contains("points 59 and 60 coincide"));
  const std::vector<Vec3> three = test::scattered_points(3);
  CHECK_THROWS_WITH(fit(three, test::sampled(three, test::franke3d)), Catch::Contains("at least 4 points"));
}

TEST_CASE("Delaunay-linear stops when cancelled and is deterministic") {
  const std::vector<Vec3> points = test::scattered_points(500);
  test::CancelledProgress cancelled;
  CHECK_THROWS_AS(DelaunayLinear().fit(points, test::sampled(points, test::franke3d), {}, cancelled), Cancelled);
  const auto a = fit(points, test::sampled(points, test::franke3d));
  const auto b = fit(points, test::sampled(points, test::franke3d));
  for (const Vec3& p : test::lattice(6, -0.2, 1.2)) CHECK(a->value(p) == b->value(p));
}
