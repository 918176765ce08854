#include "drucker_prager.h"

#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::drucker_prager {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kName = "Drucker-Prager";
const double kInvSqrt3 = 1.0 / std::sqrt(3.0);

// The choice names, in the order of Matching.
std::vector<std::string> matching_names() {
  return {"circumscribed", "middle", "inscribed"};
}
}  // namespace

Cone matched_cone(double cohesion, double friction_angle, Matching matching) {
  const double phi = friction_angle * kPi / 180.0;
  const double s = std::sin(phi), c_cos = cohesion * std::cos(phi);
  const double sqrt3 = std::sqrt(3.0);
  switch (matching) {
    case Matching::Circumscribed:
      return {2.0 * s / (sqrt3 * (3.0 - s)), 6.0 * c_cos / (sqrt3 * (3.0 - s))};
    case Matching::Middle:
      return {2.0 * s / (sqrt3 * (3.0 + s)), 6.0 * c_cos / (sqrt3 * (3.0 + s))};
    case Matching::Inscribed: {
      const double root = std::sqrt(3.0 * (3.0 + s * s));
      return {s / root, 3.0 * c_cos / root};
    }
  }
  return {};
}

DruckerPragerEnvelope::DruckerPragerEnvelope(Cone cone) : cone_(cone) {
  // (sigma1 - sigma3) / sqrt3 = alpha (sigma1 + 2 sigma3) + k when sigma2 = sigma3.
  intercept_ = cone.k / (kInvSqrt3 - cone.alpha);
  slope_ = (kInvSqrt3 + 2.0 * cone.alpha) / (kInvSqrt3 - cone.alpha);
  apex_ =
      cone.alpha > 0.0 ? -cone.k / (3.0 * cone.alpha) : -std::numeric_limits<double>::infinity();
}

double DruckerPragerEnvelope::sigma1_at_failure(double sigma3) const {
  if (!(sigma3 >= apex_)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(intercept_ + slope_ * sigma3, sigma3);  // max: rounding at the apex
}

std::optional<double> DruckerPragerEnvelope::max_shear_at_mean(double mean_stress) const {
  if (!(mean_stress >= apex_)) return 0.0;
  return std::max((intercept_ + (slope_ - 1.0) * mean_stress) / (1.0 + slope_), 0.0);
}

double DruckerPragerEnvelope::failure_margin(double sigma1, double sigma2, double sigma3) const {
  const double d12 = sigma1 - sigma2, d23 = sigma2 - sigma3, d31 = sigma3 - sigma1;
  const double root_j2 = std::sqrt((d12 * d12 + d23 * d23 + d31 * d31) / 6.0);
  return root_j2 - cone_.alpha * (sigma1 + sigma2 + sigma3) - cone_.k;
}

std::string DruckerPrager::description() const {
  return "sqrt(J2) = alpha I1 + k, a cone about the hydrostatic axis (sigma2 matters), with "
         "alpha and k from Mohr-Coulomb's c and phi: circumscribed (equal to MC in triaxial "
         "compression), middle (equal in triaxial extension) or inscribed (inside MC everywhere). "
         "Compression positive.";
}

std::vector<ParamDesc> DruckerPrager::parameters() const {
  return {
      real_param("cohesion", 2.0, "MPa", "Mohr-Coulomb cohesion c the cone is matched to.", 0.0,
                 1000.0),
      real_param("friction_angle", 35.0, "deg",
                 "Mohr-Coulomb friction angle phi the cone is matched to.", 0.0, 89.0),
      choice_param(
          "matching", "inscribed", matching_names(),
          "How the cone meets Mohr-Coulomb: circumscribed (equal in triaxial compression), middle "
          "(equal in triaxial extension) or inscribed (never stronger than MC).")};
}

std::unique_ptr<FailureEnvelope> DruckerPrager::configure(const ParamValues& params) const {
  const ParameterReader p(kName, parameters(), params);
  const double c = p.real("cohesion");
  const double phi = p.real("friction_angle");
  const std::string matching = p.choice("matching");
  if (c == 0.0 && phi == 0.0)
    throw Error(std::string(kName) +
                ": parameters 'cohesion' and 'friction_angle' are both 0: no strength at all");
  const std::vector<std::string> names = matching_names();
  const auto index = std::find(names.begin(), names.end(), matching) - names.begin();
  return std::make_unique<DruckerPragerEnvelope>(
      matched_cone(c, phi, static_cast<Matching>(index)));
}

}  // namespace adit::drucker_prager
