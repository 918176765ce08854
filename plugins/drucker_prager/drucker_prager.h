// The Drucker-Prager criterion, compression positive:
//   sqrt(J2) = alpha I1 + k,  I1 = sigma1 + sigma2 + sigma3,
//   J2 = ((sigma1 - sigma2)^2 + (sigma2 - sigma3)^2 + (sigma3 - sigma1)^2) / 6,
// a circular cone about the hydrostatic axis, so sigma2 matters: the worked
// example of a PolyaxialEnvelope. alpha and k come from Mohr-Coulomb's c and
// phi by one of three matchings (s = sin phi), all with MC's apex:
//   circumscribed  alpha = 2 s / (sqrt3 (3 - s)),  k = 6 c cos phi / (sqrt3 (3 - s))
//                  through MC's outer corners: equal to MC in triaxial
//                  compression (sigma2 = sigma3)
//   middle         alpha = 2 s / (sqrt3 (3 + s)),  k = 6 c cos phi / (sqrt3 (3 + s))
//                  through the inner corners: equal to MC in triaxial
//                  extension (sigma2 = sigma1)
//   inscribed      alpha = s / sqrt(3 (3 + s^2)),  k = 3 c cos phi / sqrt(3 (3 + s^2))
//                  touching MC's faces: inside MC everywhere
#pragma once

#include <adit/failure_criterion.h>

namespace adit::drucker_prager {

enum class Matching { Circumscribed, Middle, Inscribed };

struct Cone {
  double alpha = 0.0;  // slope of sqrt(J2) against I1
  double k = 0.0;      // sqrt(J2) at I1 = 0, MPa
};

// friction_angle in degrees, below 90.
Cone matched_cone(double cohesion, double friction_angle, Matching matching);

class DruckerPragerEnvelope : public PolyaxialEnvelope {
 public:
  explicit DruckerPragerEnvelope(Cone cone);
  // Triaxial compression: sigma1f = (k + sigma3 (1/sqrt3 + 2 alpha)) / (1/sqrt3 - alpha),
  // NaN below the apex sigma3 = -k / (3 alpha).
  double sigma1_at_failure(double sigma3) const override;
  // Of that straight line: S_max = (Q + (K - 1) p) / (1 + K), sigma1f = Q + K sigma3.
  std::optional<double> max_shear_at_mean(double mean_stress) const override;
  // sqrt(J2) - alpha I1 - k, MPa.
  double failure_margin(double sigma1, double sigma2, double sigma3) const override;
  const Cone& cone() const { return cone_; }

 private:
  Cone cone_;
  double intercept_, slope_;  // Q and K of the triaxial compression line
  double apex_;               // the hydrostatic tensile limit, -inf for alpha = 0
};

class DruckerPrager : public FailureCriterion {
 public:
  std::string id() const override { return "adit.failure_criterion.drucker_prager"; }
  std::string name() const override { return "Drucker-Prager"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const override;
};

}  // namespace adit::drucker_prager
