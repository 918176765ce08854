// Both strength factor methods for a criterion in which sigma2 matters,
// measured along paths that keep the Lode parameter (strength_factor.h):
// checked against a cone whose crossings have a closed form, and, through
// the bridge margin, against the sigma3-only formulas they must reduce to.
#include "core/strength/principal_margin.h"
#include "core/strength/strength_factor.h"
#include "core/strength/strength_fields.h"

#include "test_envelopes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

// Closed forms against a root finder that stops at ~50 bits: 1e-12 relative.
constexpr double kRelative = 1e-12;
constexpr StrengthMethod kMethods[] = {StrengthMethod::StressRatio, StrengthMethod::ShearRatio};

TEST_CASE(
    "a sigma3-only envelope is not polyaxial, and the bridge margin is sigma1 - sigma1f(sigma3)") {
  const LinearEnvelope line(false, true);
  CHECK(as_polyaxial(line) == nullptr);
  const PrincipalMargin margin(line);
  CHECK_FALSE(margin.uses_sigma2());
  CHECK(margin({40.0, 7.0, 5.0}) == Approx(40.0 - LinearEnvelope::q() - 15.0).epsilon(kRelative));
  CHECK(margin({40.0, 30.0, 5.0}) == margin({40.0, 7.0, 5.0}));
  CHECK(margin({5.0, 5.0, -20.0}) == std::numeric_limits<double>::infinity());  // below the apex
  const ConeEnvelope cone;
  CHECK(as_polyaxial(cone) == &cone);
  CHECK(PrincipalMargin(cone).uses_sigma2());
}

TEST_CASE("the path definitions reduce to the sigma3-only formulas, whatever sigma2") {
  // By hand for MC c = 10, phi = 30 at sigma1 = 40, sigma3 = 5 (strength_factor_test.cpp).
  const LinearEnvelope line(false, true);
  for (double s2 : {5.0, 12.0, 40.0}) {
    CHECK(path_strength_factor(line, 40.0, s2, 5.0, StrengthMethod::StressRatio).value ==
          Approx(1.2410254037844386).epsilon(kRelative));
    CHECK(path_strength_factor(line, 40.0, s2, 5.0, StrengthMethod::ShearRatio).value ==
          Approx(1.1377288021625364).epsilon(kRelative));
    CHECK(strength_factor(line, 40.0, s2, 5.0, StrengthMethod::ShearRatio).value ==
          Approx(1.1377288021625364).epsilon(kRelative));
  }
  // Every edge case too, on envelopes with an apex, a cutoff and a curve.
  const CutoffEnvelope cutoff;
  const GriffithEnvelope griffith;
  const UnbreakableEnvelope unbreakable;
  const std::vector<const FailureEnvelope*> envelopes{&line, &cutoff, &griffith, &unbreakable};
  for (const FailureEnvelope* envelope : envelopes)
    for (StrengthMethod method : kMethods)
      for (const auto& [s1, s3] : {std::pair{40.0, 5.0},
                                   {5.0, -1.5},
                                   {-0.5, -1.0},
                                   {10.0, -2.5},
                                   {3.0, 3.0},
                                   {-1.0, -1.0},
                                   {200.0, 0.0},
                                   {0.0, 0.0}}) {
        const StrengthFactor expected = strength_factor(*envelope, s1, s3, method);
        const StrengthFactor path =
            path_strength_factor(*envelope, s1, 0.5 * (s1 + s3), s3, method);
        CHECK(path.why == expected.why);
        if (std::isfinite(expected.value))
          CHECK(path.value == Approx(expected.value).epsilon(1e-10).margin(1e-14));
        else
          CHECK(path.value == expected.value);
      }
}

TEST_CASE("stress ratio for a cone: sigma1 grows at fixed sigma3 and Lode parameter") {
  const ConeEnvelope cone;
  for (const auto& [s1, s2, s3] :
       {std::tuple{40.0, 20.0, 5.0}, {40.0, 5.0, 5.0}, {40.0, 40.0, 5.0}, {9.0, 2.0, -1.0}}) {
    const double t = ConeEnvelope::cone_crossing(s3, s1 - s3, s2 - s3, 0.0);
    const double expected = (s3 + t * (s1 - s3)) / s1;
    const StrengthFactor sf = strength_factor(cone, s1, s2, s3, StrengthMethod::StressRatio);
    CHECK(sf.value == Approx(expected).epsilon(kRelative));
    CHECK(sf.why == StrengthCase::Regular);
    // Any order of the three.
    CHECK(strength_factor(cone, s3, s1, s2, StrengthMethod::StressRatio).value == sf.value);
  }
  // sigma2 = sigma3 is the criterion's own triaxial compression curve.
  CHECK(strength_factor(cone, 40.0, 5.0, 5.0, StrengthMethod::StressRatio).value ==
        Approx(cone.sigma1_at_failure(5.0) / 40.0).epsilon(kRelative));
}

TEST_CASE("shear ratio for a cone: shear grows at fixed (sigma1 + sigma3) / 2 and Lode parameter") {
  const ConeEnvelope cone;
  for (const auto& [s1, s2, s3] :
       {std::tuple{40.0, 20.0, 5.0}, {40.0, 5.0, 5.0}, {40.0, 40.0, 5.0}, {-1.0, -2.0, -4.0}}) {
    const double p = 0.5 * (s1 + s3), s = 0.5 * (s1 - s3);
    const double expected = ConeEnvelope::cone_crossing(p, s, s2 - p, -s);
    CHECK(strength_factor(cone, s1, s2, s3, StrengthMethod::ShearRatio).value ==
          Approx(expected).epsilon(kRelative));
  }
  // sigma1 <= 0: the stress ratio falls back to the shear ratio.
  const StrengthFactor fallback =
      strength_factor(cone, -1.0, -2.0, -4.0, StrengthMethod::StressRatio);
  CHECK(fallback.why == StrengthCase::TensileFallback);
  CHECK(fallback.value ==
        strength_factor(cone, -1.0, -2.0, -4.0, StrengthMethod::ShearRatio).value);
}

TEST_CASE("for a cone SF = 1 on the envelope, > 1 inside and < 1 beyond, by both methods") {
  const ConeEnvelope cone;
  for (double s3 : {-4.0, 0.0, 10.0, 300.0})
    for (double b : {0.0, 0.25, 0.5, 0.8, 1.0}) {
      const double t =
          ConeEnvelope::cone_crossing(s3, 1.0, b, 0.0);  // on the cone at sigma1 = s3 + t
      for (StrengthMethod method : kMethods) {
        auto sf = [&](double scale) {
          const double s1 = s3 + scale * t;
          return strength_factor(cone, s1, s3 + b * (s1 - s3), s3, method).value;
        };
        CHECK(sf(1.0) == Approx(1.0).epsilon(kRelative));
        CHECK(sf(0.9) > 1.0);
        CHECK(sf(1.1) < 1.0);
      }
    }
}

TEST_CASE("cone edge cases: beyond the apex, no shear, NaN") {
  const ConeEnvelope cone;
  for (StrengthMethod method : kMethods) {
    // (sigma3, sigma3, sigma3) beyond the apex at -5 MPa: failed in tension.
    const StrengthFactor beyond = strength_factor(cone, 10.0, 0.0, -6.0, method);
    CHECK(beyond.value == 0.0);
    CHECK(beyond.why == StrengthCase::BeyondTensile);
    CHECK(strength_factor(cone, kNaN, 1.0, 0.0, method).why == StrengthCase::Undefined);
    CHECK(std::isnan(strength_factor(cone, 5.0, kNaN, 0.0, method).value));
  }
  // Hydrostatic inside: any shear could be added; the stress ratio follows
  // triaxial compression, the sigma1f(sigma3) curve.
  const StrengthFactor shear = strength_factor(cone, 3.0, 3.0, 3.0, StrengthMethod::ShearRatio);
  CHECK(shear.value == std::numeric_limits<double>::infinity());
  CHECK(shear.why == StrengthCase::NoShear);
  CHECK(strength_factor(cone, 3.0, 3.0, 3.0, StrengthMethod::StressRatio).value ==
        Approx(cone.sigma1_at_failure(3.0) / 3.0).epsilon(kRelative));
  // At the apex itself the state is on the envelope.
  CHECK(strength_factor(cone, -5.0, -5.0, -5.0, StrengthMethod::ShearRatio).value == 1.0);
}

TEST_CASE("strength factor fields use sigma2 when the criterion does") {
  const ConeEnvelope cone;
  FieldSet fields;
  Field stress;
  stress.name = "stress";
  stress.kind = FieldKind::SymTensor;
  stress.values = {5.0, 40.0, 20.0, 0.0, 0.0, 0.0};  // principal 40, 20, 5 in some order
  fields.set(stress);
  const std::vector<double> sf = strength_factors(fields, cone, {}, "test");
  REQUIRE(sf.size() == 1);
  CHECK(sf[0] == strength_factor(cone, 40.0, 20.0, 5.0, StrengthMethod::StressRatio).value);
  CHECK(sf[0] != strength_factor(cone, 40.0, 5.0, StrengthMethod::StressRatio).value);

  // Scalar principal fields: sigma2 is required for such a criterion.
  FieldSet scalars;
  for (const auto& [name, value] : {std::pair{"sigma1", 40.0}, {"sigma3", 5.0}}) {
    Field f;
    f.name = name;
    f.kind = FieldKind::Scalar;
    f.values = {value};
    scalars.set(f);
  }
  CHECK_THROWS_WITH(strength_factors(scalars, cone, {}, "wall 'w'"), Catch::Contains("'sigma2'"));
  CHECK(strength_factors(scalars, LinearEnvelope(false, true), {}, "wall 'w'").size() == 1);
  Field s2;
  s2.name = "sigma2";
  s2.kind = FieldKind::Scalar;
  s2.values = {20.0};
  scalars.set(s2);
  CHECK(strength_factors(scalars, cone, {}, "wall 'w'")[0] == sf[0]);
}
