#include "drucker_prager.h"

#include "core/strength/strength_factor.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace adit;
using adit::core::StrengthMethod;
using adit::drucker_prager::DruckerPrager;

// The independent truth is Mohr-Coulomb written out here, c = 10 MPa,
// phi = 30 deg: sigma1f = q + K sigma3 with K = (1 + sin)/(1 - sin) = 3 and
// q = 2 c cos / (1 - sin) = 20 sqrt(3), apex -c cot(phi) = -10 sqrt(3).
// Closed forms agree to rounding: 1e-12 relative (margins 1e-12 of the
// stress scale); the host's root finder adds ~1e-15.
constexpr double kRelative = 1e-12;
const double kSqrt3 = std::sqrt(3.0);
const double kQ = 20.0 * kSqrt3;
constexpr double kK = 3.0;

namespace {

double mohr_coulomb(double sigma3) {
  return kQ + kK * sigma3;
}

std::unique_ptr<FailureEnvelope> configure(const std::string& matching, double c = 10.0,
                                           double phi = 30.0) {
  ParamValues v;
  v.set("cohesion", c);
  v.set("friction_angle", phi);
  v.set("matching", matching);
  return DruckerPrager().configure(v);
}

const PolyaxialEnvelope& polyaxial(const std::unique_ptr<FailureEnvelope>& envelope) {
  const auto* p = dynamic_cast<const PolyaxialEnvelope*>(envelope.get());
  REQUIRE(p != nullptr);
  return *p;
}

const drucker_prager::Cone& cone(const std::unique_ptr<FailureEnvelope>& envelope) {
  return dynamic_cast<const drucker_prager::DruckerPragerEnvelope&>(*envelope).cone();
}

}  // namespace

TEST_CASE("Drucker-Prager describes its parameters, matching a choice") {
  const DruckerPrager dp;
  CHECK(dp.id() == "adit.failure_criterion.drucker_prager");
  const auto params = dp.parameters();
  REQUIRE(params.size() == 3);
  CHECK(params[0].name == "cohesion");
  CHECK(params[1].name == "friction_angle");
  CHECK(params[2].name == "matching");
  CHECK(params[2].type == ParamType::Choice);
  CHECK(params[2].choices == std::vector<std::string>{"circumscribed", "middle", "inscribed"});
  CHECK(std::get<std::string>(params[2].default_value) == "inscribed");
  for (const ParamDesc& p : params) CHECK_FALSE(p.help.empty());
  CHECK_NOTHROW(polyaxial(dp.configure(ParamValues{})));  // every default is valid
}

TEST_CASE("Drucker-Prager alpha and k are the textbook matchings") {
  // By hand for sin(phi) = 1/2, c cos(phi) = 5 sqrt(3).
  const auto circumscribed = cone(configure("circumscribed"));
  CHECK(circumscribed.alpha == Approx(2.0 / (5.0 * kSqrt3)).epsilon(kRelative));
  CHECK(circumscribed.k == Approx(12.0).epsilon(kRelative));
  const auto middle = cone(configure("middle"));
  CHECK(middle.alpha == Approx(2.0 / (7.0 * kSqrt3)).epsilon(kRelative));
  CHECK(middle.k == Approx(60.0 / 7.0).epsilon(kRelative));
  const auto inscribed = cone(configure("inscribed"));
  CHECK(inscribed.alpha == Approx(1.0 / std::sqrt(39.0)).epsilon(kRelative));
  CHECK(inscribed.k == Approx(30.0 / std::sqrt(13.0)).epsilon(kRelative));
  // All three share Mohr-Coulomb's apex, I1 = -3 c cot(phi).
  for (const auto& c : {circumscribed, middle, inscribed})
    CHECK(-c.k / c.alpha == Approx(-30.0 * kSqrt3).epsilon(kRelative));
}

TEST_CASE("Circumscribed Drucker-Prager equals Mohr-Coulomb in triaxial compression") {
  const auto env = configure("circumscribed");
  const PolyaxialEnvelope& dp = polyaxial(env);
  for (double s3 : {-17.0, -5.0, 0.0, 3.0, 20.0, 200.0}) {
    const double s1 = mohr_coulomb(s3);
    CHECK(dp.sigma1_at_failure(s3) == Approx(s1).epsilon(kRelative));
    CHECK(std::abs(dp.failure_margin(s1, s3, s3)) <= kRelative * std::abs(s1));
    // The host finds the same failure state along its own paths.
    for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio})
      CHECK(core::strength_factor(dp, s1, s3, s3, method).value == Approx(1.0).epsilon(kRelative));
  }
  CHECK(dp.sigma1_at_failure(-10.0 * kSqrt3) == Approx(-10.0 * kSqrt3).epsilon(kRelative));
  CHECK(std::isnan(dp.sigma1_at_failure(-10.0 * kSqrt3 - 1e-9)));
}

TEST_CASE("Middle Drucker-Prager equals Mohr-Coulomb in triaxial extension") {
  const auto env = configure("middle");
  const PolyaxialEnvelope& dp = polyaxial(env);
  for (double s3 : {-17.0, -5.0, 0.0, 3.0, 20.0, 200.0}) {
    const double s1 = mohr_coulomb(s3);  // and sigma2 = sigma1
    CHECK(std::abs(dp.failure_margin(s1, s1, s3)) <= kRelative * std::abs(s1));
    const double inside = s3 + 0.99 * (s1 - s3), beyond = s3 + 1.01 * (s1 - s3);
    CHECK(dp.failure_margin(inside, inside, s3) < 0.0);
    CHECK(dp.failure_margin(beyond, beyond, s3) > 0.0);
    for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio})
      CHECK(core::strength_factor(dp, s1, s1, s3, method).value == Approx(1.0).epsilon(kRelative));
    // In compression it is weaker than Mohr-Coulomb: failed at MC's sigma1f.
    CHECK(dp.sigma1_at_failure(s3) < s1);
  }
}

TEST_CASE("Inscribed Drucker-Prager lies inside Mohr-Coulomb and touches each face") {
  const auto env = configure("inscribed");
  const PolyaxialEnvelope& dp = polyaxial(env);
  // On MC's face sigma1 = q + K sigma3 the margin, convex in sigma2, is
  // never negative (no MC-failed state is safe for the cone) and reaches 0
  // where the cone touches. 20001 samples of sigma2 put the sampled minimum
  // within (step)^2 of the true one: 1e-6 of the scale allows for that.
  for (double s3 : {-15.0, 0.0, 10.0, 100.0}) {
    const double s1 = mohr_coulomb(s3);
    double lowest = 1e300;
    for (int i = 0; i <= 20000; ++i) {
      const double s2 = s3 + (s1 - s3) * i / 20000.0;
      lowest = std::min(lowest, dp.failure_margin(s1, s2, s3));
    }
    const double scale = std::max(std::abs(s1), std::abs(s3));
    CHECK(lowest >= -kRelative * scale);
    CHECK(lowest <= 1e-6 * scale);
  }
}

TEST_CASE("The three cones nest: inscribed inside middle inside circumscribed") {
  const auto inscribed = configure("inscribed"), middle = configure("middle"),
             circumscribed = configure("circumscribed");
  for (double b : {0.0, 0.3, 0.7, 1.0})
    for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio}) {
      const double s1 = 60.0, s3 = 5.0, s2 = s3 + b * (s1 - s3);
      const double a = core::strength_factor(*inscribed, s1, s2, s3, method).value;
      const double m = core::strength_factor(*middle, s1, s2, s3, method).value;
      const double c = core::strength_factor(*circumscribed, s1, s2, s3, method).value;
      CHECK(a < m);
      CHECK(m < c);
    }
}

TEST_CASE(
    "Drucker-Prager with phi = 0 is von Mises: in compression sigma1f - sigma3 = 2c "
    "(circumscribed)") {
  const auto env = configure("circumscribed", 7.0, 0.0);
  CHECK(cone(env).alpha == 0.0);
  CHECK(cone(env).k == Approx(14.0 / kSqrt3).epsilon(kRelative));
  for (double s3 : {-1e4, 0.0, 30.0})
    CHECK(env->sigma1_at_failure(s3) - s3 == Approx(14.0).epsilon(1e-10));
}

TEST_CASE("Drucker-Prager's closed-form failure circle is that of its compression line") {
  const auto env = configure("inscribed");
  for (double p : {-20.0, -5.0, 0.0, 22.5, 300.0}) {
    const double s = *env->max_shear_at_mean(p);
    if (s > 0.0) CHECK(env->sigma1_at_failure(p - s) == Approx(p + s).epsilon(kRelative));
  }
  CHECK(*env->max_shear_at_mean(-1000.0) == 0.0);
}

TEST_CASE("Drucker-Prager refuses bad parameters, naming them") {
  CHECK_THROWS_WITH(configure("outer"),
                    Catch::Contains("'matching'") && Catch::Contains("inscribed"));
  CHECK_THROWS_WITH(configure("inscribed", -1.0), Catch::Contains("'cohesion'"));
  CHECK_THROWS_WITH(configure("inscribed", 10.0, 90.0), Catch::Contains("'friction_angle'"));
  CHECK_THROWS_WITH(configure("inscribed", 0.0, 0.0), Catch::Contains("'cohesion'"));
  ParamValues typo;
  typo.set("matchng", std::string("middle"));
  CHECK_THROWS_WITH(DruckerPrager().configure(typo),
                    Catch::Contains("unknown parameter 'matchng'"));
  CHECK_NOTHROW(configure("middle", 0.0, 89.0));  // range ends are valid
}
