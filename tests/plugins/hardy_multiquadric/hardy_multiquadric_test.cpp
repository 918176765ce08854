// Hardy multiquadric, global and localized: exact at the data, linear
// fields reproduced (the linear term), accuracy on Franke's function, the
// conditioning check, duplicates, cancellation and determinism.
#include "hardy_multiquadric.h"
#include "interpolation_samples.h"
#include "partition_of_unity.h"

#include <catch2/catch.hpp>

using namespace adit;
using adit::hardy_multiquadric::HardyMultiquadric;

namespace {

std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                 const std::string& method, const std::string& c = "") {
  ParamValues params;
  params.set("method", std::string(method));
  if (!c.empty()) params.set("c", std::string(c));
  SilentProgress progress;
  return HardyMultiquadric().fit(points, values, params, progress);
}

}  // namespace

TEST_CASE("the multiquadric reproduces its data at the data points, global and local") {
  const std::vector<Vec3> points = test::scattered_points(600);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  for (const char* method : {"global", "local"}) {
    INFO(method);
    const auto s = fit(points, values, method);
    // The values are O(1); both solve small dense systems exactly.
    CHECK(test::max_error(*s, points, test::franke3d) < 1e-9);
  }
}

TEST_CASE("the multiquadric reproduces linear fields (its linear term), also at mine coordinates") {
  const Vec3 offset{500000, 6900000, -1200};
  for (const Vec3 at : {Vec3{}, offset}) {
    const std::vector<Vec3> points = test::scattered_points(400, at);
    const std::vector<double> values = test::sampled(points, test::linear_field, at);
    for (const char* method : {"global", "local"}) {
      INFO(method << " at offset " << at.y);
      const auto s = fit(points, values, method);
      CHECK(test::max_error(*s, test::lattice(7, 0.05, 0.95, at), test::linear_field, at) < 1e-8);
    }
  }
}

TEST_CASE("the multiquadric approximates Franke's 3D function") {
  const std::vector<Vec3> points = test::scattered_points(1500);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  const std::vector<Vec3> probes = test::lattice(10, 0.1, 0.9);
  // Measured: global 2.6e-3, local 3.7e-3 RMS (values range about 1.2);
  // the tolerance is 1.6 to 2.3 times that.
  CHECK(test::rms_error(*fit(points, values, "global"), probes, test::franke3d) < 6e-3);
  CHECK(test::rms_error(*fit(points, values, "local"), probes, test::franke3d) < 6e-3);
}

TEST_CASE("the local multiquadric is continuous across its patches") {
  const std::vector<Vec3> points = test::scattered_points(3000);
  const auto s = fit(points, test::sampled(points, test::franke3d), "local");
  // Along a line through many patches, neighbouring samples 1e-5 apart
  // differ by no more than the function's slope allows (|grad| < 10).
  double worst_jump = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a{0.1 + 0.8 * i / 2000.0, 0.37, 0.61};
    worst_jump = std::max(worst_jump, std::abs(s->value(a + Vec3{1e-5, 0, 0}) - s->value(a)));
  }
  CHECK(worst_jump < 1e-3);
}

TEST_CASE("the multiquadric's c defaults to the data spacing and is honoured when given") {
  const std::vector<Vec3> points = test::scattered_points(200);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  const auto by_default = fit(points, values, "global");
  const auto given = fit(points, values, "global", "0.5");
  const Vec3 between{0.5, 0.5, 0.5};
  CHECK(by_default->value(between) != given->value(between));
  CHECK_THROWS_WITH(fit(points, values, "global", "-1"), Catch::Contains("'c' must be positive"));
  CHECK_THROWS_WITH(fit(points, values, "global", "abc"), Catch::Contains("'c'"));
}

TEST_CASE("an ill-conditioned global system is refused with a message saying what to change") {
  const std::vector<Vec3> points = test::scattered_points(800);
  // c a thousand times the box: the kernel is almost flat, the matrix singular.
  CHECK_THROWS_WITH(fit(points, test::sampled(points, test::franke3d), "global", "1000"),
                    Catch::Contains("ill-conditioned") && Catch::Contains("smaller c"));
}

TEST_CASE("coinciding points are refused naming both") {
  std::vector<Vec3> points = test::scattered_points(50);
  points[31] = points[4];
  CHECK_THROWS_WITH(fit(points, test::sampled(points, test::franke3d), "local"),
                    Catch::Contains("points 4 and 31 coincide"));
}

TEST_CASE("the multiquadric fit stops when cancelled and is deterministic") {
  const std::vector<Vec3> points = test::scattered_points(3000);
  const std::vector<double> values = test::sampled(points, test::franke3d);
  test::CancelledProgress cancelled;
  CHECK_THROWS_AS(HardyMultiquadric().fit(points, values, {}, cancelled), Cancelled);
  const auto a = fit(points, values, "auto"), b = fit(points, values, "auto");
  for (const Vec3& p : test::lattice(5, -0.2, 1.2)) CHECK(a->value(p) == b->value(p));
}

TEST_CASE("auto fits small sets globally and large ones locally") {
  const std::vector<Vec3> large = test::scattered_points(2000);
  const auto s = fit(large, test::sampled(large, test::franke3d), "auto");
  CHECK(dynamic_cast<const hardy_multiquadric::PartitionOfUnityInterpolant*>(s.get()) != nullptr);
  const std::vector<Vec3> small = test::scattered_points(300);
  const auto t = fit(small, test::sampled(small, test::franke3d), "auto");
  CHECK(dynamic_cast<const hardy_multiquadric::PartitionOfUnityInterpolant*>(t.get()) == nullptr);
}
