#include "mohr_coulomb.h"

#include "core/strength/failure_circle.h"
#include "core/strength/strength_factor.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using adit::core::StrengthMethod;
using adit::mohr_coulomb::MohrCoulomb;

// Expected values from c = 10 MPa, phi = 30 deg by hand: tan(60) = sqrt(3),
// k = 3, q = 20 sqrt(3) = 34.641016151377546, apex -10 sqrt(3). Only
// rounding separates them from the code: 1e-13 relative.
constexpr double kRelative = 1e-13;

namespace {
ParamValues values(double c, double phi) {
  ParamValues v;
  v.set("cohesion", c);
  v.set("friction_angle", phi);
  return v;
}
}  // namespace

TEST_CASE("Mohr-Coulomb describes its parameters") {
  const MohrCoulomb mc;
  CHECK(mc.id() == "adit.failure_criterion.mohr_coulomb");
  const auto params = mc.parameters();
  REQUIRE(params.size() == 4);
  CHECK(params[0].name == "cohesion");
  CHECK(params[0].unit == "MPa");
  CHECK(params[1].name == "friction_angle");
  CHECK(params[1].unit == "deg");
  CHECK(params[2].type == ParamType::Boolean);
  for (const ParamDesc& p : params) CHECK_FALSE(p.help.empty());
  CHECK_NOTHROW(mc.configure(ParamValues{}));  // every default is valid
}

TEST_CASE("Mohr-Coulomb sigma1 at failure") {
  const auto env = MohrCoulomb().configure(values(10.0, 30.0));
  CHECK(env->sigma1_at_failure(0.0) == Approx(34.641016151377546).epsilon(kRelative));
  CHECK(env->sigma1_at_failure(5.0) == Approx(49.641016151377546).epsilon(kRelative));
  const double apex = -10.0 * std::sqrt(3.0);
  CHECK(env->sigma1_at_failure(apex) == Approx(apex).epsilon(kRelative));
  CHECK(std::isnan(env->sigma1_at_failure(apex - 1e-9)));
}

TEST_CASE("Mohr-Coulomb strength factor by both methods") {
  const auto env = MohrCoulomb().configure(values(10.0, 30.0));
  // sigma1 = 40, sigma3 = 5: 49.641016151377546 / 40; and p = 22.5, S = 17.5,
  // S_max = c cos(30) + p sin(30) = 5 sqrt(3) + 11.25 = 19.910254037844386.
  CHECK(core::strength_factor(*env, 40.0, 5.0, StrengthMethod::StressRatio).value ==
        Approx(1.2410254037844386).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 40.0, 5.0, StrengthMethod::ShearRatio).value ==
        Approx(1.1377288021625364).epsilon(kRelative));
  REQUIRE(env->max_shear_at_mean(22.5));
  CHECK(*env->max_shear_at_mean(22.5) == Approx(19.910254037844386).epsilon(kRelative));
}

TEST_CASE("Mohr-Coulomb closed-form failure circle matches the host's numerical one") {
  const MohrCoulomb mc;
  for (bool cutoff : {false, true}) {
    ParamValues v = values(10.0, 30.0);
    v.set("tension_cutoff", cutoff);
    v.set("tensile_strength", 2.0);
    const auto env = mc.configure(v);
    for (double p : {-1.9, -1.0, 0.0, 3.0, 13.0, 14.0, 22.5, 300.0})
      CHECK(*env->max_shear_at_mean(p) ==
            Approx(core::failure_circle_radius_numerical(*env, p)).epsilon(1e-12));
  }
}

TEST_CASE("Mohr-Coulomb with phi = 0 is Tresca: S_max = c at every mean stress") {
  const auto env = MohrCoulomb().configure(values(7.0, 0.0));
  for (double p : {-1e4, -50.0, 0.0, 30.0}) {
    CHECK(*env->max_shear_at_mean(p) == Approx(7.0).epsilon(kRelative));
    CHECK(core::failure_circle_radius_numerical(*env, p) == Approx(7.0).epsilon(1e-12));
  }
  CHECK(env->sigma1_at_failure(-1e6) == Approx(-1e6 + 14.0).epsilon(kRelative));
}

TEST_CASE("Mohr-Coulomb tensile cutoff") {
  ParamValues v = values(10.0, 30.0);
  v.set("tension_cutoff", true);
  v.set("tensile_strength", 2.0);
  const auto env = MohrCoulomb().configure(v);
  CHECK(env->sigma1_at_failure(-2.0) == Approx(34.641016151377546 - 6.0).epsilon(kRelative));
  CHECK(std::isnan(env->sigma1_at_failure(-2.01)));
  // Circle at p = 3 limited by the cutoff: S_max = p + T0 = 5.
  CHECK(*env->max_shear_at_mean(3.0) == Approx(5.0).epsilon(kRelative));
  CHECK(core::strength_factor(*env, 10.0, -2.5, StrengthMethod::ShearRatio).value == 0.0);

  // A tensile strength past the apex is capped at the apex.
  v.set("tensile_strength", 50.0);
  const auto capped = MohrCoulomb().configure(v);
  CHECK(std::isnan(capped->sigma1_at_failure(-17.33)));
  CHECK_FALSE(std::isnan(capped->sigma1_at_failure(-17.32)));
}

TEST_CASE("Mohr-Coulomb refuses out-of-range and unknown parameters, naming them") {
  const MohrCoulomb mc;
  CHECK_THROWS_WITH(mc.configure(values(-1.0, 30.0)), Catch::Contains("'cohesion'"));
  CHECK_THROWS_WITH(mc.configure(values(10.0, 90.0)), Catch::Contains("'friction_angle'"));
  CHECK_THROWS_WITH(mc.configure(values(10.0, std::nan(""))), Catch::Contains("'friction_angle'"));
  CHECK_THROWS_WITH(mc.configure(values(0.0, 0.0)), Catch::Contains("'cohesion'"));
  ParamValues typo = values(10.0, 30.0);
  typo.set("cohesoin", 3.0);
  CHECK_THROWS_WITH(mc.configure(typo), Catch::Contains("unknown parameter 'cohesoin'"));
  ParamValues text = values(10.0, 30.0);
  text.set("cohesion", std::string("ten"));
  CHECK_THROWS_AS(mc.configure(text), Error);
  CHECK_NOTHROW(mc.configure(values(0.0, 89.0)));  // the range ends are valid
}
