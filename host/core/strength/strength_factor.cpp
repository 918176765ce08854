#include "core/strength/strength_factor.h"

#include "core/strength/failure_circle.h"
#include "core/strength/principal_margin.h"

#include <adit/error.h>

#include <algorithm>
#include <array>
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

// The shear ratio along the path from (p, p, p) that keeps p and b: to the
// state at t = 1, to the envelope at t = S_max / S.
StrengthFactor path_shear_ratio(const PrincipalMargin& margin, const PrincipalStresses& s,
                                StrengthCase regular) {
  const double mean = 0.5 * (s.sigma1 + s.sigma3);
  const double shear = 0.5 * (s.sigma1 - s.sigma3);
  const PrincipalStresses centre{mean, mean, mean};
  const double at_centre = margin(centre);
  if (std::isnan(at_centre)) return {kNaN, StrengthCase::Undefined};
  if (shear == 0.0) return {at_centre < 0.0 ? kInfinity : 1.0, StrengthCase::NoShear};
  const double t = path_crossing(margin, centre, {shear, s.sigma2 - mean, -shear});
  if (std::isnan(t)) return {kNaN, StrengthCase::Undefined};
  return {t, regular};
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

StrengthFactor strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma2,
                               double sigma3, StrengthMethod method) {
  if (!as_polyaxial(envelope)) {
    if (!std::isfinite(sigma2)) return {kNaN, StrengthCase::Undefined};
    return strength_factor(envelope, sigma1, sigma3, method);
  }
  return path_strength_factor(envelope, sigma1, sigma2, sigma3, method);
}

StrengthFactor path_strength_factor(const FailureEnvelope& envelope, double sigma1, double sigma2,
                                    double sigma3, StrengthMethod method) {
  std::array<double, 3> sorted{sigma1, sigma2, sigma3};
  if (!std::all_of(sorted.begin(), sorted.end(), [](double v) { return std::isfinite(v); }))
    return {kNaN, StrengthCase::Undefined};
  std::sort(sorted.begin(), sorted.end(), [](double a, double b) { return a > b; });
  const PrincipalStresses s{sorted[0], sorted[1], sorted[2]};
  const PrincipalMargin margin(envelope);

  // (sigma3, sigma3, sigma3) beyond the envelope: below the tensile limit.
  const PrincipalStresses base{s.sigma3, s.sigma3, s.sigma3};
  const double at_base = margin(base);
  if (std::isnan(at_base)) return {kNaN, StrengthCase::Undefined};
  if (at_base > 0.0) return {0.0, StrengthCase::BeyondTensile};

  if (method == StrengthMethod::ShearRatio) return path_shear_ratio(margin, s, StrengthCase::Regular);
  if (!(s.sigma1 > 0.0)) return path_shear_ratio(margin, s, StrengthCase::TensileFallback);

  // sigma1 grows at fixed sigma3 and b; without shear b is undefined and the
  // path is triaxial compression (sigma2 = sigma3), the sigma1f(sigma3) curve.
  const double reach = s.sigma1 - s.sigma3;
  const PrincipalStresses direction =
      reach > 0.0 ? PrincipalStresses{reach, s.sigma2 - s.sigma3, 0.0} : PrincipalStresses{1.0, 0.0, 0.0};
  const double t = path_crossing(margin, base, direction);
  if (std::isnan(t)) return {kNaN, StrengthCase::Undefined};
  if (std::isinf(t)) return {kInfinity, StrengthCase::Regular};
  const double sigma1_failure = s.sigma3 + t * direction.sigma1;
  return {std::max(sigma1_failure / s.sigma1, 0.0), StrengthCase::Regular};
}

}  // namespace adit::core
