// The original Hoek-Brown criterion (compression positive):
//   sigma1f = sigma3 + sqrt(m sigma_c sigma3 + s sigma_c^2),
// defined down to the tensile limit sigma3 = -s sigma_c / m.
#pragma once

#include <adit/failure_criterion.h>

namespace adit::hoek_brown {

class HoekBrownEnvelope : public FailureEnvelope {
 public:
  HoekBrownEnvelope(double sigma_c, double m, double s);
  double sigma1_at_failure(double sigma3) const override;
  std::optional<double> max_shear_at_mean(double mean_stress) const override;
  double tensile_limit() const { return tensile_limit_; }

 private:
  double sigma_c_, m_, s_;
  double tensile_limit_;
};

class HoekBrown : public FailureCriterion {
 public:
  std::string id() const override { return "adit.failure_criterion.hoek_brown"; }
  std::string name() const override { return "Hoek-Brown (original)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override;
};

}  // namespace adit::hoek_brown
