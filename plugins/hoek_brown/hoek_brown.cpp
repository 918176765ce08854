#include "hoek_brown.h"

#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::hoek_brown {

namespace {
constexpr const char* kName = "Hoek-Brown";
}  // namespace

HoekBrownEnvelope::HoekBrownEnvelope(double sigma_c, double m, double s)
    : sigma_c_(sigma_c), m_(m), s_(s),
      tensile_limit_(m > 0.0 ? -s * sigma_c / m : -std::numeric_limits<double>::infinity()) {}

double HoekBrownEnvelope::sigma1_at_failure(double sigma3) const {
  if (!(sigma3 >= tensile_limit_)) return std::numeric_limits<double>::quiet_NaN();
  // max: rounding just above the tensile limit must not give sqrt(-tiny).
  return sigma3 + std::sqrt(std::max(m_ * sigma_c_ * sigma3 + s_ * sigma_c_ * sigma_c_, 0.0));
}

// p + S = (p - S) + sqrt(m sc (p - S) + s sc^2) gives 4 S^2 + b S - C = 0
// with b = m sc, C = m sc p + s sc^2; the positive root written without
// cancellation.
std::optional<double> HoekBrownEnvelope::max_shear_at_mean(double mean_stress) const {
  const double b = m_ * sigma_c_;
  const double c = b * mean_stress + s_ * sigma_c_ * sigma_c_;
  if (!(c > 0.0)) return 0.0;
  return 2.0 * c / (b + std::sqrt(b * b + 16.0 * c));
}

std::string HoekBrown::description() const {
  return "sigma1f = sigma3 + sqrt(m sigma_c sigma3 + s sigma_c^2) (Hoek and Brown, 1980). "
         "Compression positive.";
}

std::vector<ParamDesc> HoekBrown::parameters() const {
  return {real_param("sigma_c", 100.0, "MPa", "Uniaxial compressive strength of the intact rock.", 0.001, 1000.0),
          real_param("m", 10.0, "", "Hoek-Brown constant m of the rock mass.", 0.0, 100.0),
          real_param("s", 1.0, "", "Hoek-Brown constant s (1 for intact rock).", 0.0, 1.0)};
}

std::unique_ptr<FailureEnvelope> HoekBrown::configure(const ParamValues& params) const {
  const ParameterReader p(kName, parameters(), params);
  const double sigma_c = p.real("sigma_c");
  const double m = p.real("m");
  const double s = p.real("s");
  if (m == 0.0 && s == 0.0)
    throw Error(std::string(kName) + ": parameters 'm' and 's' are both 0: no strength at all");
  return std::make_unique<HoekBrownEnvelope>(sigma_c, m, s);
}

}  // namespace adit::hoek_brown
