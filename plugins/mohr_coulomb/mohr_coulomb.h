// The Mohr-Coulomb criterion in principal stresses (compression positive):
//   sigma1f = q + k sigma3,  k = tan^2(45 + phi/2),  q = 2 c tan(45 + phi/2),
// optionally with a tensile cutoff sigma3 >= -T0.
#pragma once

#include <adit/failure_criterion.h>

namespace adit::mohr_coulomb {

class MohrCoulombEnvelope : public FailureEnvelope {
 public:
  // friction_angle in degrees; tensile_strength < 0 means no cutoff.
  MohrCoulombEnvelope(double cohesion, double friction_angle, double tensile_strength);
  double sigma1_at_failure(double sigma3) const override;
  std::optional<double> max_shear_at_mean(double mean_stress) const override;
  // The most tensile sigma3 the envelope reaches (-inf for phi = 0 without a cutoff).
  double tensile_limit() const { return tensile_limit_; }

 private:
  double cohesion_, sin_phi_, cos_phi_;
  double q_, k_;
  double tensile_limit_;
  bool cutoff_;
};

class MohrCoulomb : public FailureCriterion {
 public:
  std::string id() const override { return "adit.failure_criterion.mohr_coulomb"; }
  std::string name() const override { return "Mohr-Coulomb"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override;
};

}  // namespace adit::mohr_coulomb
