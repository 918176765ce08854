// The generalized Hoek-Brown criterion, 2002 edition (Hoek, Carranza-Torres
// and Corkum), compression positive:
//   sigma1f = sigma3 + sigma_ci (m_b sigma3 / sigma_ci + s)^a
//   m_b = m_i exp((GSI - 100) / (28 - 14 D))
//   s   = exp((GSI - 100) / (9 - 3 D))
//   a   = 1/2 + (exp(-GSI / 15) - exp(-20 / 3)) / 6
// defined down to the tensile limit sigma3 = -s sigma_ci / m_b.
#pragma once

#include <adit/failure_criterion.h>

namespace adit::generalized_hoek_brown {

struct RockMassConstants {
  double m_b = 0, s = 0, a = 0;
};

RockMassConstants rock_mass_constants(double gsi, double m_i, double disturbance);

// No closed-form failure circle for a != 1/2: the host finds it numerically.
class GeneralizedHoekBrownEnvelope : public FailureEnvelope {
 public:
  GeneralizedHoekBrownEnvelope(double sigma_ci, const RockMassConstants& constants);
  double sigma1_at_failure(double sigma3) const override;
  const RockMassConstants& constants() const { return constants_; }
  double tensile_limit() const { return tensile_limit_; }

 private:
  double sigma_ci_;
  RockMassConstants constants_;
  double tensile_limit_;
};

class GeneralizedHoekBrown : public FailureCriterion {
 public:
  std::string id() const override { return "adit.failure_criterion.generalized_hoek_brown"; }
  std::string name() const override { return "Generalized Hoek-Brown (2002)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override;
};

}  // namespace adit::generalized_hoek_brown
