// The strength factor (factor of safety) of a stress state against any
// failure envelope, by one of two methods. docs/strength-factor.md gives the
// definitions and every edge case; the summary:
//
//   stress ratio  SF = sigma1f(sigma3) / sigma1
//   shear ratio   SF = S_max / S, S = (sigma1 - sigma3) / 2, S_max the radius
//                 of the failure circle at the same mean stress
//                 (Hoek, Carvalho and Diederichs)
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
StrengthFactor strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma3,
                               StrengthMethod method);

}  // namespace adit::core
