#include "core/strength/strength_factor.h"

#include "core/strength/failure_circle.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace adit::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

StrengthFactor shear_ratio(const FailureEnvelope& envelope, double sigma1, double sigma3,
                           StrengthCase regular) {
  const double mean = 0.5 * (sigma1 + sigma3);
  const double shear = 0.5 * (sigma1 - sigma3);
  const double max_shear = failure_circle_radius(envelope, mean);
  if (std::isnan(max_shear)) return {kNaN, StrengthCase::Undefined};
  if (shear == 0.0) {
    // The hydrostatic point inside the envelope can take any amount of
    // shear; exactly at the tensile apex it is on the envelope.
    if (max_shear > 0.0) return {kInfinity, StrengthCase::NoShear};
    return {1.0, StrengthCase::NoShear};
  }
  return {max_shear / shear, regular};
}

}  // namespace

const char* strength_method_name(StrengthMethod method) {
  switch (method) {
    case StrengthMethod::StressRatio: return "stress_ratio";
    case StrengthMethod::ShearRatio: return "shear_ratio";
  }
  return "unknown";
}

StrengthMethod parse_strength_method(const std::string& name) {
  for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio})
    if (name == strength_method_name(method)) return method;
  throw Error("unknown strength factor method '" + name +
              "' (expected 'stress_ratio' or 'shear_ratio')");
}

StrengthFactor strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma3,
                               StrengthMethod method) {
  if (!std::isfinite(sigma1) || !std::isfinite(sigma3)) return {kNaN, StrengthCase::Undefined};
  if (sigma1 < sigma3) std::swap(sigma1, sigma3);

  // Below the tensile limit the envelope has no sigma1 at failure (NaN), or
  // one below sigma3, which no principal stress state can have.
  const double sigma1_failure = envelope.sigma1_at_failure(sigma3);
  if (std::isnan(sigma1_failure) || sigma1_failure < sigma3)
    return {0.0, StrengthCase::BeyondTensile};

  if (method == StrengthMethod::ShearRatio)
    return shear_ratio(envelope, sigma1, sigma3, StrengthCase::Regular);

  // sigma1f / sigma1 only measures anything for a compressive sigma1; a
  // negative quotient means sigma1 > sigma1f with sigma1f tensile: failed.
  if (sigma1 > 0.0) return {std::max(sigma1_failure / sigma1, 0.0), StrengthCase::Regular};
  return shear_ratio(envelope, sigma1, sigma3, StrengthCase::TensileFallback);
}

}  // namespace adit::core
