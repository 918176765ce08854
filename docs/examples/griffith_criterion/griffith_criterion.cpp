// The Griffith criterion (plane form, Griffith 1924) as an Adit failure
// criterion: one parameter, the tensile strength T0. Compression positive:
//
//   (sigma1 - sigma3)^2 = 8 T0 (sigma1 + sigma3)   where sigma1 + 3 sigma3 >= 0
//   sigma3 = -T0                                    otherwise
//
// Solved for sigma1: sigma1f = sigma3 + 4 T0 + 4 sqrt(T0 (T0 + sigma3)) for
// sigma3 >= -T0, so the unconfined strength is 8 T0.
#include <adit/parameter_reading.h>
#include <adit/plugin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace griffith {

class GriffithEnvelope : public adit::FailureEnvelope {
 public:
  explicit GriffithEnvelope(double tensile_strength) : t0_(tensile_strength) {}

  double sigma1_at_failure(double sigma3) const override {
    // Below the tensile limit no sigma1 is safe: the SDK's convention is NaN.
    if (!(sigma3 >= -t0_)) return std::numeric_limits<double>::quiet_NaN();
    return sigma3 + 4.0 * t0_ + 4.0 * std::sqrt(t0_ * (t0_ + sigma3));
  }

  // Optional: the failure circle at mean stress p in closed form. From
  // p + S = f(p - S): S^2 = 4 T0 p, valid while the circle stays right of
  // sigma3 = -T0 (p >= T0); below that it touches the cutoff, S = p + T0.
  std::optional<double> max_shear_at_mean(double p) const override {
    if (p >= t0_) return 2.0 * std::sqrt(t0_ * p);
    return std::max(p + t0_, 0.0);
  }

 private:
  double t0_;
};

class Griffith : public adit::FailureCriterion {
 public:
  std::string id() const override { return "example.failure_criterion.griffith"; }
  std::string name() const override { return "Griffith"; }
  std::string description() const override {
    return "(sigma1 - sigma3)^2 = 8 T0 (sigma1 + sigma3), tension cutoff sigma3 = -T0. Compression positive.";
  }

  std::vector<adit::ParamDesc> parameters() const override {
    return {adit::real_param("tensile_strength", 5.0, "MPa",
                             "Uniaxial tensile strength T0 (the unconfined compressive strength is 8 T0).", 0.01, 100.0)};
  }

  std::unique_ptr<adit::FailureEnvelope> configure(const adit::ParamValues& params) const override {
    // Default, range and unknown names all come from parameters() above.
    const adit::ParameterReader p(*this, params);
    return std::make_unique<GriffithEnvelope>(p.real("tensile_strength"));
  }
};

}  // namespace griffith

ADIT_PLUGIN("example.griffith", "Griffith failure criterion (example)", "1.0.0", "failure-criterion") {
  registrar.add<griffith::Griffith>();
}
