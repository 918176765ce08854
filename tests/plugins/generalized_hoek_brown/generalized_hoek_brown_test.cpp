#include "generalized_hoek_brown.h"

#include "core/strength/strength_factor.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using adit::core::StrengthMethod;
using adit::generalized_hoek_brown::GeneralizedHoekBrown;
using adit::generalized_hoek_brown::rock_mass_constants;

// Expected values computed independently with mpmath at 30 digits: the
// constants straight from the 2002 formulas, the failure circles with
// findroot on p + S = f(p - S). The code differs by rounding in exp and pow
// (constants: 1e-14) and by the root finder's tolerance (SF: 1e-12).

namespace {
ParamValues values(double sigma_ci, double gsi, double m_i, double d) {
  ParamValues v;
  v.set("sigma_ci", sigma_ci);
  v.set("gsi", gsi);
  v.set("m_i", m_i);
  v.set("disturbance", d);
  return v;
}
}  // namespace

TEST_CASE("generalized Hoek-Brown constants m_b, s, a for known GSI, m_i, D") {
  struct Case {
    double gsi, m_i, d, m_b, s, a;
  };
  const Case cases[] = {
      {50, 10, 0.0, 1.6767724875179709, 0.0038659201394728067, 0.50573355992431876},
      {65, 25, 0.7, 3.6539139267885623, 0.0062669607663442654, 0.50197518248926686},
      {30, 7, 1.0, 0.04716562899359827, 8.574939102672292e-6, 0.52234377490587881},
      {100, 10, 0.0, 10.0, 1.0, 0.5},
  };
  for (const Case& c : cases) {
    const auto k = rock_mass_constants(c.gsi, c.m_i, c.d);
    CHECK(k.m_b == Approx(c.m_b).epsilon(1e-14));
    CHECK(k.s == Approx(c.s).epsilon(1e-14));
    CHECK(k.a == Approx(c.a).epsilon(1e-14));
  }
}

TEST_CASE("generalized Hoek-Brown strength factor by both methods") {
  // sigma_ci = 80 MPa, GSI 50, m_i 10, D 0; tensile limit -s sigma_ci / m_b = -0.18444578108245582.
  const auto env = GeneralizedHoekBrown().configure(values(80.0, 50.0, 10.0, 0.0));
  CHECK_FALSE(env->max_shear_at_mean(10.0));  // no closed form: the host solves
  struct State {
    double s1, s3, sigma1f, stress_ratio, shear_ratio;
  };
  const State states[] = {
      {30.0, 4.0, 27.363655267456869, 0.9121218422485623, 0.95718537343012487},
      {20.0, 1.0, 13.340612487372322, 0.66703062436861611, 0.89147842543549732},
  };
  for (const State& s : states) {
    CHECK(env->sigma1_at_failure(s.s3) == Approx(s.sigma1f).epsilon(1e-13));
    CHECK(core::strength_factor(*env, s.s1, s.s3, StrengthMethod::StressRatio).value ==
          Approx(s.stress_ratio).epsilon(1e-13));
    CHECK(core::strength_factor(*env, s.s1, s.s3, StrengthMethod::ShearRatio).value ==
          Approx(s.shear_ratio).epsilon(1e-12));
  }
  // At the tensile limit f = sigma3, but f' is infinite there: a rounding
  // error d in sigma3 shows as sigma_ci (m_b d / sigma_ci)^a ~ 1e-7.
  CHECK(env->sigma1_at_failure(-0.18444578108245582) == Approx(-0.18444578108245582).margin(1e-6));
  CHECK(std::isnan(env->sigma1_at_failure(-0.185)));
  CHECK(core::strength_factor(*env, 12.0, -0.2, StrengthMethod::ShearRatio).value == 0.0);
}

TEST_CASE("generalized Hoek-Brown with GSI 100, D 0 is the original criterion with s = 1") {
  const auto env = GeneralizedHoekBrown().configure(values(100.0, 100.0, 10.0, 0.0));
  for (double s3 : {-5.0, 0.0, 5.0, 40.0})
    CHECK(env->sigma1_at_failure(s3) ==
          Approx(s3 + std::sqrt(10.0 * 100.0 * s3 + 100.0 * 100.0)).epsilon(1e-13));
  // Uniaxial circle 100 / 0 on the envelope: S_max at p = 50 is 50.
  CHECK(core::strength_factor(*env, 100.0, 0.0, StrengthMethod::ShearRatio).value == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("generalized Hoek-Brown refuses out-of-range and unknown parameters, naming them") {
  const GeneralizedHoekBrown ghb;
  CHECK_NOTHROW(ghb.configure(ParamValues{}));
  CHECK_THROWS_WITH(ghb.configure(values(80, 101, 10, 0)), Catch::Contains("'gsi'"));
  CHECK_THROWS_WITH(ghb.configure(values(80, 50, 0.5, 0)), Catch::Contains("'m_i'"));
  CHECK_THROWS_WITH(ghb.configure(values(80, 50, 10, 1.2)), Catch::Contains("'disturbance'"));
  CHECK_THROWS_WITH(ghb.configure(values(-3, 50, 10, 0)), Catch::Contains("'sigma_ci'"));
  ParamValues typo = values(80, 50, 10, 0);
  typo.set("D", 0.5);
  CHECK_THROWS_WITH(ghb.configure(typo), Catch::Contains("unknown parameter 'D'"));
  for (const ParamDesc& p : ghb.parameters()) CHECK_FALSE(p.help.empty());
}
