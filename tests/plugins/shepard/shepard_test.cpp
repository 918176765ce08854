// Shepard inverse-distance weighting (exact, constants only) and the
// modified quadratic Shepard method (exact, reproduces quadratics), with
// accuracy on Franke's function.
#include "interpolation_samples.h"
#include "inverse_distance.h"
#include "quadratic_shepard.h"

#include <catch2/catch.hpp>

using namespace adit;

namespace {

template <class Method>
std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                 ParamValues params = {}) {
  SilentProgress progress;
  return Method().fit(points, values, params, progress);
}

double quadratic_field(const Vec3& p) {
  return 1 + p.x - 2 * p.y + 0.5 * p.z + 3 * p.x * p.x - p.y * p.z + 0.25 * p.x * p.z + 2 * p.z * p.z;
}

}  // namespace

TEMPLATE_TEST_CASE("Shepard methods reproduce the data at the data points and constant fields", "",
                   shepard::InverseDistance, shepard::QuadraticShepard) {
  const std::vector<Vec3> points = test::scattered_points(500);
  const auto s = fit<TestType>(points, test::sampled(points, test::franke3d));
  CHECK(TestType().exact());
  CHECK(test::max_error(*s, points, test::franke3d) < 1e-12);
  const auto constant = fit<TestType>(points, std::vector<double>(points.size(), -4.5));
  CHECK(test::max_error(*constant, test::lattice(6, -0.5, 1.5), [](const Vec3&) { return -4.5; }) < 1e-12);
}

TEST_CASE("inverse-distance weighting does not reproduce linear fields: flat spots at the data") {
  const std::vector<Vec3> points = test::scattered_points(300);
  const auto s = fit<shepard::InverseDistance>(points, test::sampled(points, test::linear_field));
  // The theory: s has zero gradient at every data point (p > 1), so a
  // slope-1.5 field is missed by a visible amount between points.
  CHECK(test::max_error(*s, test::lattice(6, 0.1, 0.9), test::linear_field) > 1e-2);
}

TEST_CASE("inverse-distance power and neighbour count change the result, and 0 neighbours means all") {
  const std::vector<Vec3> points = test::scattered_points(200);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  ParamValues p3, all, all_by_count;
  p3.set("power", 3.0);
  all.set("neighbours", 0LL);
  all_by_count.set("neighbours", 200LL);
  const Vec3 q{0.4, 0.6, 0.5};
  CHECK(fit<shepard::InverseDistance>(points, values)->value(q) != fit<shepard::InverseDistance>(points, values, p3)->value(q));
  CHECK(fit<shepard::InverseDistance>(points, values, all)->value(q) ==
        Approx(fit<shepard::InverseDistance>(points, values, all_by_count)->value(q)).epsilon(1e-14));
}

TEST_CASE("the modified quadratic Shepard method reproduces quadratic fields, also at mine coordinates") {
  const Vec3 offset{400000, 7100000, -900};
  for (const Vec3 at : {Vec3{}, offset}) {
    INFO("offset " << at.y);
    const std::vector<Vec3> points = test::scattered_points(400, at);
    const auto s = fit<shepard::QuadraticShepard>(points, test::sampled(points, quadratic_field, at));
    // Each nodal quadratic is the field itself; rounding in the local fits only.
    CHECK(test::max_error(*s, test::lattice(6, 0.0, 1.0, at), quadratic_field, at) < 1e-7);
  }
}

TEST_CASE("Shepard methods approximate Franke's 3D function") {
  const std::vector<Vec3> points = test::scattered_points(2000);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  const std::vector<Vec3> probes = test::lattice(10, 0.1, 0.9);
  // Measured: inverse distance 2.2e-2, quadratic Shepard 2.0e-3 RMS
  // (values range about 1.2); tolerances about twice that.
  CHECK(test::rms_error(*fit<shepard::InverseDistance>(points, values), probes, test::franke3d) < 5e-2);
  CHECK(test::rms_error(*fit<shepard::QuadraticShepard>(points, values), probes, test::franke3d) < 4e-3);
}

TEMPLATE_TEST_CASE("Shepard methods refuse coinciding points, stop when cancelled and are deterministic", "",
                   shepard::InverseDistance, shepard::QuadraticShepard) {
  std::vector<Vec3> points = test::scattered_points(300);
  std::vector<Vec3> doubled = points;
  doubled[250] = doubled[12];
  CHECK_THROWS_WITH(fit<TestType>(doubled, test::sampled(doubled, test::franke3d)),
                    Catch::Contains("points 12 and 250 coincide"));
  test::CancelledProgress cancelled;
  CHECK_THROWS_AS(TestType().fit(points, test::sampled(points, test::franke3d), {}, cancelled), Cancelled);
  const auto a = fit<TestType>(points, test::sampled(points, test::franke3d));
  const auto b = fit<TestType>(points, test::sampled(points, test::franke3d));
  for (const Vec3& p : test::lattice(5, -0.2, 1.2)) CHECK(a->value(p) == b->value(p));
}
