#include "generalized_hoek_brown.h"

#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::generalized_hoek_brown {

namespace {
constexpr const char* kName = "Generalized Hoek-Brown";
}  // namespace

RockMassConstants rock_mass_constants(double gsi, double m_i, double disturbance) {
  RockMassConstants k;
  k.m_b = m_i * std::exp((gsi - 100.0) / (28.0 - 14.0 * disturbance));
  k.s = std::exp((gsi - 100.0) / (9.0 - 3.0 * disturbance));
  k.a = 0.5 + (std::exp(-gsi / 15.0) - std::exp(-20.0 / 3.0)) / 6.0;
  return k;
}

GeneralizedHoekBrownEnvelope::GeneralizedHoekBrownEnvelope(double sigma_ci, const RockMassConstants& constants)
    : sigma_ci_(sigma_ci), constants_(constants),
      tensile_limit_(-constants.s * sigma_ci / constants.m_b) {}

double GeneralizedHoekBrownEnvelope::sigma1_at_failure(double sigma3) const {
  if (!(sigma3 >= tensile_limit_)) return std::numeric_limits<double>::quiet_NaN();
  // max: rounding just above the tensile limit must not give pow(-tiny, a).
  const double base = std::max(constants_.m_b * sigma3 / sigma_ci_ + constants_.s, 0.0);
  return sigma3 + sigma_ci_ * std::pow(base, constants_.a);
}

std::string GeneralizedHoekBrown::description() const {
  return "sigma1f = sigma3 + sigma_ci (m_b sigma3/sigma_ci + s)^a, with m_b, s, a from GSI, m_i and D "
         "(Hoek, Carranza-Torres and Corkum, 2002). Compression positive.";
}

std::vector<ParamDesc> GeneralizedHoekBrown::parameters() const {
  return {real_param("sigma_ci", 100.0, "MPa", "Uniaxial compressive strength of the intact rock.", 0.001, 1000.0),
          real_param("gsi", 50.0, "", "Geological Strength Index of the rock mass.", 5.0, 100.0),
          real_param("m_i", 10.0, "", "Hoek-Brown constant m_i of the intact rock.", 1.0, 50.0),
          real_param("disturbance", 0.0, "",
                     "Disturbance factor D: 0 undisturbed, 1 heavily disturbed by blasting or relaxation.", 0.0, 1.0)};
}

std::unique_ptr<FailureEnvelope> GeneralizedHoekBrown::configure(const ParamValues& params) const {
  const ParameterReader p(kName, parameters(), params);
  const double sigma_ci = p.real("sigma_ci");
  const double gsi = p.real("gsi");
  const double m_i = p.real("m_i");
  const double d = p.real("disturbance");
  return std::make_unique<GeneralizedHoekBrownEnvelope>(sigma_ci, rock_mass_constants(gsi, m_i, d));
}

}  // namespace adit::generalized_hoek_brown
