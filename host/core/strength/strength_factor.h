// The strength factor (factor of safety) of a stress state against any
// failure envelope, by one of two methods. docs/strength-factor.md gives the
// definitions and every edge case; the summary:
//
//   stress ratio  SF = sigma1f(sigma3) / sigma1
//   shear ratio   SF = S_max / S, S = (sigma1 - sigma3) / 2, S_max the radius
//                 of the failure circle at the same mean stress
//                 (Hoek, Carvalho and Diederichs)
//
// For a criterion in which sigma2 matters (a PolyaxialEnvelope) both are
// measured along a straight path that keeps the shape of the stress, the
// Lode parameter b = (sigma2 - sigma3) / (sigma1 - sigma3): the stress ratio
// from (sigma3, sigma3, sigma3) with sigma3 held, the shear ratio from
// (p, p, p) with p = (sigma1 + sigma3) / 2 held. For a sigma3-only criterion
// these are the formulas above exactly.
//
// Both methods agree on which states have failed: SF < 1 exactly when the
// state is beyond the envelope, SF = 1 on it. Stresses compression positive.
#pragma once

#include <adit/failure_criterion.h>

#include <string>

namespace adit::core {

enum class StrengthMethod { StressRatio, ShearRatio };

// "stress_ratio" / "shear_ratio": the names used in model files and options.
const char* strength_method_name(StrengthMethod method);
// Throws adit::Error listing the accepted names.
StrengthMethod parse_strength_method(const std::string& name);

// Why the value is what it is (docs/strength-factor.md, "Edge cases").
enum class StrengthCase {
  Regular,          // the method's formula
  BeyondTensile,    // sigma3 below the envelope's tensile limit: SF = 0
  NoShear,          // sigma1 == sigma3 inside the envelope: SF = +inf
  TensileFallback,  // stress ratio with sigma1 <= 0: the shear ratio is used
  Undefined,        // NaN or infinite stress, or a criterion without an answer: NaN
};

struct StrengthFactor {
  double value = 0.0;
  StrengthCase why = StrengthCase::Regular;
};

// sigma1 and sigma3 may come in either order; the larger is taken as sigma1.
// For a PolyaxialEnvelope this is the triaxial compression case, sigma2 = sigma3.
StrengthFactor strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma3,
                               StrengthMethod method);

// All three principal stresses, in any order. A sigma3-only envelope
// ignores sigma2 (the same value as above).
StrengthFactor strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma2,
                               double sigma3, StrengthMethod method);

// The path definitions for any envelope, sigma3-only ones through the bridge
// margin sigma1 - sigma1f(sigma3) (principal_margin.h): what
// strength_factor uses for a PolyaxialEnvelope, and equal to the formulas
// above for the others (the tests hold it to them). Any order.
StrengthFactor path_strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma2,
                                    double sigma3, StrengthMethod method);

}  // namespace adit::core
