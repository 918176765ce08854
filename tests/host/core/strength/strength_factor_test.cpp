#include "core/strength/strength_factor.h"

#include "test_envelopes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit::core;
using namespace adit::core::test;

// Expected values computed by hand from c = 10 MPa, phi = 30 deg (see
// test_envelopes.h); the only error is rounding, plus the root finder's
// ~1e-15 for the numerical circle.
constexpr double kRelative = 1e-12;

TEST_CASE("stress ratio: sigma1f(sigma3) / sigma1 for Mohr-Coulomb") {
  const LinearEnvelope line(false, true);
  // sigma3 = 5: sigma1f = 20 sqrt(3) + 15 = 49.641016151377546.
  const StrengthFactor sf = strength_factor(line, 40.0, 5.0, StrengthMethod::StressRatio);
  CHECK(sf.value == Approx(1.2410254037844386).epsilon(kRelative));
  CHECK(sf.why == StrengthCase::Regular);
  // Order of the two principal stresses does not matter.
  CHECK(strength_factor(line, 5.0, 40.0, StrengthMethod::StressRatio).value == sf.value);
}

TEST_CASE("shear ratio: S_max / S for Mohr-Coulomb, closed form and numerical") {
  // p = 22.5, S = 17.5, S_max = 5 sqrt(3) + 11.25 = 19.910254037844386.
  const double expected = 1.1377288021625364;
  CHECK(strength_factor(LinearEnvelope(true, true), 40.0, 5.0, StrengthMethod::ShearRatio).value ==
        Approx(expected).epsilon(kRelative));
  CHECK(strength_factor(LinearEnvelope(false, true), 40.0, 5.0, StrengthMethod::ShearRatio).value ==
        Approx(expected).epsilon(kRelative));
}

TEST_CASE("both methods give 1 on the envelope and agree on failure") {
  const LinearEnvelope line(false, true);
  for (double s3 : {-17.0, -10.0, -3.0, 0.0, 2.0, 50.0}) {
    const double s1 = line.sigma1_at_failure(s3);
    CHECK(strength_factor(line, s1, s3, StrengthMethod::StressRatio).value == Approx(1.0).epsilon(1e-12));
    CHECK(strength_factor(line, s1, s3, StrengthMethod::ShearRatio).value == Approx(1.0).epsilon(1e-12));
    for (double scale : {0.9, 1.1}) {
      const double sigma1 = s3 + scale * (s1 - s3);
      const bool failed = scale > 1.0;
      CHECK((strength_factor(line, sigma1, s3, StrengthMethod::StressRatio).value < 1.0) == failed);
      CHECK((strength_factor(line, sigma1, s3, StrengthMethod::ShearRatio).value < 1.0) == failed);
    }
  }
}

TEST_CASE("beyond the tensile limit the strength factor is 0 by both methods") {
  for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio}) {
    // NaN below the apex (the contract) and a line continued below it.
    for (bool nan_below : {true, false}) {
      const StrengthFactor sf = strength_factor(LinearEnvelope(false, nan_below), 5.0, -20.0, method);
      CHECK(sf.value == 0.0);
      CHECK(sf.why == StrengthCase::BeyondTensile);
    }
    const StrengthFactor cut = strength_factor(CutoffEnvelope(), 10.0, -2.5, method);
    CHECK(cut.value == 0.0);
    CHECK(cut.why == StrengthCase::BeyondTensile);
  }
}

TEST_CASE("stress ratio with a tensile sigma1 falls back to the shear ratio") {
  const LinearEnvelope line(false, true);
  // sigma1 = -1, sigma3 = -5: p = -3, S = 2, S_max = 5 sqrt(3) - 1.5.
  const StrengthFactor sf = strength_factor(line, -1.0, -5.0, StrengthMethod::StressRatio);
  CHECK(sf.why == StrengthCase::TensileFallback);
  CHECK(sf.value == Approx((5.0 * std::sqrt(3.0) - 1.5) / 2.0).epsilon(kRelative));
  // sigma1 = 0 is not compressive either.
  CHECK(strength_factor(line, 0.0, -5.0, StrengthMethod::StressRatio).why == StrengthCase::TensileFallback);
}

TEST_CASE("a compressive sigma1 above a tensile sigma1f gives 0, not a negative factor") {
  const LinearEnvelope line(false, true);
  // sigma3 = -15: sigma1f = 20 sqrt(3) - 45 = -10.36 < 0 < sigma1.
  CHECK(strength_factor(line, 1.0, -15.0, StrengthMethod::StressRatio).value == 0.0);
}

TEST_CASE("zero shear: infinite inside the envelope, 1 at the apex") {
  const LinearEnvelope line(false, true);
  const StrengthFactor inside = strength_factor(line, 7.0, 7.0, StrengthMethod::ShearRatio);
  CHECK(std::isinf(inside.value));
  CHECK(inside.why == StrengthCase::NoShear);
  // The stress ratio needs no shear: sigma1f(7) / 7.
  CHECK(strength_factor(line, 7.0, 7.0, StrengthMethod::StressRatio).value ==
        Approx((LinearEnvelope::q() + 21.0) / 7.0).epsilon(kRelative));
  const double apex = LinearEnvelope::apex();
  const LinearEnvelope with_closed_form(true, true);
  CHECK(strength_factor(with_closed_form, apex, apex, StrengthMethod::ShearRatio).value == Approx(1.0));
}

TEST_CASE("NaN and infinite stresses, and criteria without an answer, give NaN") {
  const LinearEnvelope line(false, true);
  for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio}) {
    CHECK(std::isnan(strength_factor(line, kNaN, 1.0, method).value));
    CHECK(std::isnan(strength_factor(line, 1.0, kNaN, method).value));
    CHECK(strength_factor(line, std::numeric_limits<double>::infinity(), 1.0, method).why ==
          StrengthCase::Undefined);
  }
  CHECK(std::isnan(strength_factor(DecreasingEnvelope(), 10.0, 5.0, StrengthMethod::ShearRatio).value));
}

TEST_CASE("method names round-trip and unknown names are refused") {
  for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio})
    CHECK(parse_strength_method(strength_method_name(method)) == method);
  CHECK_THROWS_WITH(parse_strength_method("ratio"), Catch::Contains("'ratio'") && Catch::Contains("shear_ratio"));
}
