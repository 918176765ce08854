// Failure judged from all three principal stresses, for any criterion: a
// PolyaxialEnvelope's own failure_margin, or, for the simple sigma3-only
// form, the bridge margin = sigma1 - sigma1f(sigma3) (sigma2 plays no part).
// And where a straight path in principal stress space meets the envelope,
// which is what both strength factor methods measure for a criterion that
// depends on sigma2 (docs/strength-factor.md, "The intermediate stress").
// Stresses compression positive, MPa.
#pragma once

#include <adit/failure_criterion.h>

namespace adit::core {

// nullptr for an envelope of the sigma3-only form.
const PolyaxialEnvelope* as_polyaxial(const FailureEnvelope& envelope);

struct PrincipalStresses {
  double sigma1 = 0.0, sigma2 = 0.0, sigma3 = 0.0;
};

class PrincipalMargin {
 public:
  explicit PrincipalMargin(const FailureEnvelope& envelope);
  bool uses_sigma2() const { return polyaxial_ != nullptr; }
  // < 0 inside, 0 on the envelope, > 0 beyond. The bridge is +inf where
  // sigma1f(sigma3) is NaN (below the tensile limit: beyond at any sigma1).
  double operator()(const PrincipalStresses& s) const;

 private:
  const FailureEnvelope& envelope_;
  const PolyaxialEnvelope* polyaxial_;
};

// The t >= 0 at which start + t direction meets the envelope, start being
// inside (margin < 0): +inf when the path never leaves it, 0 when start is
// not inside, NaN when the margin is NaN at start. Doubling from t = 1 to a
// bracket, bisection while the margin is not finite at an end, then TOMS 748
// (Boost.Math) to about 50 bits. One crossing is the criterion's contract
// (PolyaxialEnvelope), so the first sign change found is the crossing.
double path_crossing(const PrincipalMargin& margin, const PrincipalStresses& start,
                     const PrincipalStresses& direction);

}  // namespace adit::core
