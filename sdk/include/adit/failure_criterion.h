// Failure criteria give the major principal stress at failure for a minor
// principal stress (compression positive, MPa); the host turns that into
// strength factor fields. A criterion that depends on the intermediate
// principal stress too returns a PolyaxialEnvelope (below).
#pragma once

#include <adit/component.h>

#include <memory>
#include <optional>

namespace adit {

// A criterion with its parameters fixed: the simple form, sigma1 at failure
// from sigma3 alone (Mohr-Coulomb, Hoek-Brown, ...).
class ADIT_SDK_API FailureEnvelope {
 public:
  virtual ~FailureEnvelope() = default;
  // Non-decreasing in sigma3, never below it; NaN below the tensile limit.
  virtual double sigma1_at_failure(double sigma3) const = 0;
  // Closed-form radius of the Mohr circle centred at mean stress
  // (sigma1 + sigma3) / 2 touching the envelope, when the criterion has one;
  // the host solves for it numerically otherwise.
  virtual std::optional<double> max_shear_at_mean(double mean_stress) const {
    (void)mean_stress;
    return std::nullopt;
  }
};

// The form for criteria in which sigma2 matters (Drucker-Prager,
// Mogi-Coulomb, modified Lade, ...): failure judged from all three principal
// stresses. The host recognises it by type (dynamic_cast) and then computes
// both strength factors from failure_margin (docs/strength-factor.md); for a
// plain FailureEnvelope it bridges with margin = sigma1 - sigma1f(sigma3).
// A derived class rather than new virtuals on FailureEnvelope, so criteria
// built against an older SDK keep their layout.
class ADIT_SDK_API PolyaxialEnvelope : public FailureEnvelope {
 public:
  // The state sigma1 >= sigma2 >= sigma3 against the envelope: < 0 inside
  // (safe), 0 on it, > 0 beyond, in any unit (MPa for most). Continuous and
  // defined (not NaN) for every finite state, and every ray from a safe
  // hydrostatic state (p, p, p) crosses 0 once: true when the safe region
  // is convex, as for all the criteria above.
  virtual double failure_margin(double sigma1, double sigma2, double sigma3) const = 0;
  // sigma1_at_failure(sigma3) (inherited, still required) is the envelope in
  // triaxial compression, sigma2 = sigma3: where laboratory tests are, what
  // the host plots in the sigma1-sigma3 plane. It must agree with
  // failure_margin(sigma1_at_failure(s3), s3, s3) = 0.
};

class ADIT_SDK_API FailureCriterion : public Component {
 public:
  // Throws adit::Error naming the parameter when a value is out of range.
  // May return a PolyaxialEnvelope.
  virtual std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const = 0;
};

}  // namespace adit
