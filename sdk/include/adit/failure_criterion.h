// Failure criteria give the major principal stress at failure for a minor
// principal stress (compression positive, MPa); the host turns that into
// strength factor fields.
#pragma once

#include <adit/component.h>

#include <memory>
#include <optional>

namespace adit {

// A criterion with its parameters fixed.
class ADIT_SDK_API FailureEnvelope {
 public:
  virtual ~FailureEnvelope() = default;
  virtual double sigma1_at_failure(double sigma3) const = 0;
  // Closed-form radius of the Mohr circle centred at mean stress
  // (sigma1 + sigma3) / 2 touching the envelope, when the criterion has one;
  // the host solves for it numerically otherwise.
  virtual std::optional<double> max_shear_at_mean(double mean_stress) const {
    (void)mean_stress;
    return std::nullopt;
  }
};

class ADIT_SDK_API FailureCriterion : public Component {
 public:
  // Throws adit::Error naming the parameter when a value is out of range.
  virtual std::unique_ptr<FailureEnvelope> configure(const ParamValues& params) const = 0;
};

}  // namespace adit
