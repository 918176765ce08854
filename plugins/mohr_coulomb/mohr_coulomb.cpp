#include "mohr_coulomb.h"

#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::mohr_coulomb {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kName = "Mohr-Coulomb";
}  // namespace

MohrCoulombEnvelope::MohrCoulombEnvelope(double cohesion, double friction_angle, double tensile_strength)
    : cohesion_(cohesion), cutoff_(tensile_strength >= 0.0) {
  const double phi = friction_angle * kPi / 180.0;
  sin_phi_ = std::sin(phi);
  cos_phi_ = std::cos(phi);
  const double t = std::tan(kPi / 4.0 + phi / 2.0);
  k_ = t * t;
  q_ = 2.0 * cohesion * t;
  // The envelope meets sigma1 = sigma3 at the apex -c cot(phi).
  const double apex = sin_phi_ > 0.0 ? -cohesion * cos_phi_ / sin_phi_ : -std::numeric_limits<double>::infinity();
  tensile_limit_ = cutoff_ ? std::max(apex, -tensile_strength) : apex;
}

double MohrCoulombEnvelope::sigma1_at_failure(double sigma3) const {
  if (!(sigma3 >= tensile_limit_)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(q_ + k_ * sigma3, sigma3);  // max: rounding at the apex
}

std::optional<double> MohrCoulombEnvelope::max_shear_at_mean(double mean_stress) const {
  if (!(mean_stress >= tensile_limit_)) return 0.0;
  double radius = cohesion_ * cos_phi_ + mean_stress * sin_phi_;
  // The cutoff is the vertical line sigma_n = -T0 in the Mohr plane.
  if (cutoff_) radius = std::min(radius, mean_stress - tensile_limit_);
  return std::max(radius, 0.0);
}

std::string MohrCoulomb::description() const {
  return "sigma1f = q + sigma3 tan^2(45 + phi/2), q = 2c tan(45 + phi/2); optional tensile cutoff "
         "sigma3 >= -T0. Compression positive.";
}

std::vector<ParamDesc> MohrCoulomb::parameters() const {
  return {real_param("cohesion", 2.0, "MPa", "Cohesion c of the rock mass.", 0.0, 1000.0),
          real_param("friction_angle", 35.0, "deg", "Friction angle phi of the rock mass.", 0.0, 89.0),
          boolean_param("tension_cutoff", false, "Limit tension to the tensile strength T0 (sigma3 >= -T0)."),
          real_param("tensile_strength", 0.0, "MPa",
                     "Tensile strength T0, used when tension_cutoff is on; capped at the apex c cot(phi).", 0.0, 1000.0)};
}

std::unique_ptr<FailureEnvelope> MohrCoulomb::configure(const ParamValues& params) const {
  const ParameterReader p(kName, parameters(), params);
  const double c = p.real("cohesion");
  const double phi = p.real("friction_angle");
  const bool cutoff = p.boolean("tension_cutoff");
  const double t0 = p.real("tensile_strength");
  if (c == 0.0 && phi == 0.0)
    throw Error(std::string(kName) + ": parameters 'cohesion' and 'friction_angle' are both 0: no strength at all");
  return std::make_unique<MohrCoulombEnvelope>(c, phi, cutoff ? t0 : -1.0);
}

}  // namespace adit::mohr_coulomb
