// The polyharmonic spline (orders 1 and 3) with its linear term: exact at
// the data, reproduces linear fields, accuracy on Franke's function, the
// point limit, duplicates and determinism.
#include "interpolation_samples.h"
#include "polyharmonic_spline.h"

#include <catch2/catch.hpp>

using namespace adit;
using adit::polyharmonic_spline::PolyharmonicSpline;

namespace {

std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                 const std::string& order = "1") {
  ParamValues params;
  params.set("order", order);
  SilentProgress progress;
  return PolyharmonicSpline().fit(points, values, params, progress);
}

}  // namespace

TEST_CASE("the polyharmonic spline reproduces its data and linear fields, for both orders") {
  const Vec3 offset{300000, 6500000, -2000};
  for (const std::string order : {"1", "3"}) {
    for (const Vec3 at : {Vec3{}, offset}) {
      INFO("order " << order << ", offset " << at.y);
      const std::vector<Vec3> points = test::scattered_points(500, at);
      const auto s = fit(points, test::sampled(points, test::franke3d, at), order);
      CHECK(test::max_error(*s, points, test::franke3d, at) < 1e-8);
      const auto linear = fit(points, test::sampled(points, test::linear_field, at), order);
      CHECK(test::max_error(*linear, test::lattice(6, -0.5, 1.5, at), test::linear_field, at) < 1e-8);
    }
  }
}

TEST_CASE("the polyharmonic spline approximates Franke's 3D function") {
  const std::vector<Vec3> points = test::scattered_points(1500);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  const std::vector<Vec3> probes = test::lattice(10, 0.1, 0.9);
  // Measured: order 1 4.7e-3, order 3 1.8e-3 RMS (values range about 1.2);
  // tolerances about twice that.
  CHECK(test::rms_error(*fit(points, values, "1"), probes, test::franke3d) < 1e-2);
  CHECK(test::rms_error(*fit(points, values, "3"), probes, test::franke3d) < 4e-3);
}

TEST_CASE("the polyharmonic spline refuses more points than max_points, naming the alternative") {
  const std::vector<Vec3> points = test::scattered_points(50);
  ParamValues params;
  params.set("max_points", 49LL);
  SilentProgress progress;
  CHECK_THROWS_WITH(PolyharmonicSpline().fit(points, test::sampled(points, test::franke3d), params, progress),
                    Catch::Contains("50 points exceed max_points = 49") && Catch::Contains("hardy_multiquadric"));
}

TEST_CASE("the polyharmonic spline refuses coinciding points, stops when cancelled and is deterministic") {
  std::vector<Vec3> points = test::scattered_points(200);
  std::vector<Vec3> doubled = points;
  doubled[199] = doubled[0];
  CHECK_THROWS_WITH(fit(doubled, test::sampled(doubled, test::franke3d)), Catch::Contains("points 0 and 199 coincide"));
  test::CancelledProgress cancelled;
  CHECK_THROWS_AS(PolyharmonicSpline().fit(points, test::sampled(points, test::franke3d), {}, cancelled), Cancelled);
  const auto a = fit(points, test::sampled(points, test::franke3d));
  const auto b = fit(points, test::sampled(points, test::franke3d));
  for (const Vec3& p : test::lattice(5, -0.2, 1.2)) CHECK(a->value(p) == b->value(p));
}
