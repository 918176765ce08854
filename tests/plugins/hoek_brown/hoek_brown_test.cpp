#include "hoek_brown.h"

#include "core/strength/failure_circle.h"
#include "core/strength/strength_factor.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using adit::core::StrengthMethod;
using adit::hoek_brown::HoekBrown;

// Expected values from the formulas by hand and, for the rock-mass case, from
// mpmath at 30 digits (findroot on p + S = f(p - S)); the code differs by
// rounding and the root finder: 1e-12 relative.
constexpr double kRelative = 1e-12;

namespace {
ParamValues values(double sigma_c, double m, double s) {
  ParamValues v;
  v.set("sigma_c", sigma_c);
  v.set("m", m);
  v.set("s", s);
  return v;
}
}  // namespace

TEST_CASE("Hoek-Brown describes its parameters") {
  const HoekBrown hb;
  CHECK(hb.id() == "adit.failure_criterion.hoek_brown");
  const auto params = hb.parameters();
  REQUIRE(params.size() == 3);
  CHECK(params[0].name == "sigma_c");
  CHECK(params[0].unit == "MPa");
  CHECK(params[2].max == 1.0);
  for (const ParamDesc& p : params) CHECK_FALSE(p.help.empty());
  CHECK_NOTHROW(hb.configure(ParamValues{}));
}

TEST_CASE("Hoek-Brown intact rock: sigma_c = 100, m = 10, s = 1") {
  const auto env = HoekBrown().configure(values(100.0, 10.0, 1.0));
  CHECK(env->sigma1_at_failure(0.0) == Approx(100.0).epsilon(kRelative));
  // 5 + sqrt(10 * 100 * 5 + 100^2) = 5 + sqrt(15000).
  CHECK(env->sigma1_at_failure(5.0) == Approx(127.4744871391589).epsilon(kRelative));
  // Tensile limit -s sigma_c / m = -10.
  CHECK(env->sigma1_at_failure(-10.0) == Approx(-10.0).epsilon(kRelative));
  CHECK(std::isnan(env->sigma1_at_failure(-10.001)));
  // p = 50: 4 S^2 + 1000 S - 60000 = 0, S = 50 (the uniaxial circle 100 / 0).
  REQUIRE(env->max_shear_at_mean(50.0));
  CHECK(*env->max_shear_at_mean(50.0) == Approx(50.0).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 100.0, 0.0, StrengthMethod::ShearRatio).value == Approx(1.0).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 80.0, 5.0, StrengthMethod::StressRatio).value ==
        Approx(127.4744871391589 / 80.0).epsilon(kRelative));
}

TEST_CASE("Hoek-Brown rock mass: sigma_c = 60, m = 2, s = 0.004, sigma1 = 25, sigma3 = 2") {
  const auto env = HoekBrown().configure(values(60.0, 2.0, 0.004));
  CHECK(env->sigma1_at_failure(2.0) == Approx(17.949921629901509).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 25.0, 2.0, StrengthMethod::StressRatio).value ==
        Approx(0.71799686519606035).epsilon(kRelative));
  CHECK(*env->max_shear_at_mean(13.5) == Approx(10.171412356083637).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 25.0, 2.0, StrengthMethod::ShearRatio).value ==
        Approx(0.88447063965944671).epsilon(kRelative));
  // Beyond the tensile limit -0.12: 0 by both methods.
  CHECK(core::strength_factor(*env, 25.0, -0.13, StrengthMethod::ShearRatio).value == 0.0);
  CHECK(core::strength_factor(*env, 25.0, -0.13, StrengthMethod::StressRatio).value == 0.0);
}

TEST_CASE("Hoek-Brown closed-form failure circle matches the host's numerical one") {
  for (double m : {0.0, 2.0, 10.0}) {
    const auto env = HoekBrown().configure(values(60.0, m, 0.004));
    for (double p : {-0.05, 0.0, 1.0, 13.5, 200.0})
      CHECK(*env->max_shear_at_mean(p) == Approx(core::failure_circle_radius_numerical(*env, p)).epsilon(1e-12));
  }
}

TEST_CASE("Hoek-Brown refuses out-of-range and unknown parameters, naming them") {
  const HoekBrown hb;
  CHECK_THROWS_WITH(hb.configure(values(0.0, 10.0, 1.0)), Catch::Contains("'sigma_c'"));
  CHECK_THROWS_WITH(hb.configure(values(100.0, -1.0, 1.0)), Catch::Contains("'m'"));
  CHECK_THROWS_WITH(hb.configure(values(100.0, 10.0, 1.5)), Catch::Contains("'s'"));
  CHECK_THROWS_WITH(hb.configure(values(100.0, 0.0, 0.0)), Catch::Contains("'m' and 's'"));
  ParamValues typo = values(100.0, 10.0, 1.0);
  typo.set("sigma_ci", 3.0);
  CHECK_THROWS_WITH(hb.configure(typo), Catch::Contains("unknown parameter 'sigma_ci'"));
}
