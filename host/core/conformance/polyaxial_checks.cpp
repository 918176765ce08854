#include "core/conformance/polyaxial_checks.h"

#include "core/strength/principal_margin.h"
#include "core/strength/strength_factor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace adit::core::conformance {
namespace {

constexpr int kSigma3Samples = 61;
// b = (sigma2 - sigma3) / (sigma1 - sigma3): compression, between, extension.
constexpr double kLodeParameters[] = {0.0, 0.25, 0.5, 0.75, 1.0};
// As for the sigma3 form: SF on the envelope to 1e-6, margins to 1e-9 of
// the scale (a criterion's formula may lose a few digits).
constexpr double kEnvelopeTolerance = 1e-6;
constexpr double kMarginTolerance = 1e-9;

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string state(double s1, double s2, double s3) {
  return "(" + number(s1) + ", " + number(s2) + ", " + number(s3) + ")";
}

class PolyaxialChecks {
 public:
  PolyaxialChecks(const PolyaxialEnvelope& envelope, double scale, Report& report)
      : envelope_(envelope), margin_(envelope), scale_(scale), report_(report) {
    for (int i = 0; i < kSigma3Samples; ++i)
      sigma3_.push_back(scale * (-1.0 + 4.0 * i / (kSigma3Samples - 1)));
  }

  void run() {
    check_defined();
    check_compression_agrees();
    check_paths();
  }

 private:
  // Defined for every finite state: on the hydrostatic axis, in compression,
  // in extension, far in tension.
  void check_defined() {
    std::string problem;
    for (double s3 : sigma3_)
      for (double b : kLodeParameters)
        for (double reach : {0.0, 0.5 * scale_, 5.0 * scale_}) {
          const double s1 = s3 + reach, s2 = s3 + b * reach;
          if (problem.empty() && std::isnan(envelope_.failure_margin(s1, s2, s3)))
            problem = "failure_margin" + state(s1, s2, s3) + " is NaN";
        }
    report_.expect(problem.empty(), "polyaxial: failure_margin is defined for every finite state",
                   problem);
  }

  // margin(sigma1f(s3), s3, s3) = 0, negative just inside, positive beyond.
  void check_compression_agrees() {
    std::string problem;
    for (double s3 : sigma3_) {
      const double s1 = envelope_.sigma1_at_failure(s3);
      if (!std::isfinite(s1) || s1 - s3 < 1e-6 * scale_ || !problem.empty()) continue;
      const double on = envelope_.failure_margin(s1, s3, s3);
      const double gap = s1 - s3;
      const double inside = envelope_.failure_margin(s3 + 0.99 * gap, s3, s3);
      const double beyond = envelope_.failure_margin(s3 + 1.01 * gap, s3, s3);
      if (!(std::abs(on) <= kMarginTolerance * std::max(scale_, std::abs(s1)) && inside < 0.0 &&
            beyond > 0.0))
        problem = "sigma3 = " + number(s3) + ", sigma1f = " + number(s1) + ": margin on it " +
                  number(on) + ", 1% inside " + number(inside) + ", 1% beyond " + number(beyond);
    }
    report_.expect(problem.empty(),
                   "polyaxial: failure_margin is 0 on sigma1_at_failure in triaxial compression "
                   "(sigma2 = sigma3)",
                   problem);
  }

  // For each sigma3 and b: the failure state on the stress-ratio path, then
  // SF there by both methods (the shear ratio's path is another one), SF
  // at 90% and 110% of the way, and one sign change along the path.
  void check_paths() {
    std::string on, sides, once;
    for (double s3 : sigma3_) {
      if (!(margin_({s3, s3, s3}) < 0.0)) continue;  // below the tensile limit
      for (double b : kLodeParameters) {
        const double t = path_crossing(margin_, {s3, s3, s3}, {scale_, b * scale_, 0.0});
        if (!std::isfinite(t) || t < 1e-6) continue;
        auto at = [&](double fraction, StrengthMethod method) {
          const double reach = fraction * t * scale_;
          return strength_factor(envelope_, s3 + reach, s3 + b * reach, s3, method).value;
        };
        for (StrengthMethod method : {StrengthMethod::StressRatio, StrengthMethod::ShearRatio}) {
          const std::string label = std::string(strength_method_name(method)) +
                                    " at sigma3 = " + number(s3) + ", b = " + number(b);
          const double sf = at(1.0, method);
          if (on.empty() && !(std::abs(sf - 1.0) <= kEnvelopeTolerance))
            on = label + ": SF = " + number(sf);
          const double below = at(0.9, method), above = at(1.1, method);
          if (sides.empty() && !(below > 1.0 && above < 1.0))
            sides = label + ": SF inside = " + number(below) + ", beyond = " + number(above);
        }
        if (once.empty()) once = sign_changes(s3, b, t);
      }
    }
    report_.expect(on.empty(),
                   "polyaxial: SF = 1 on the envelope by both methods at every Lode parameter", on);
    report_.expect(sides.empty(),
                   "polyaxial: SF > 1 inside the envelope and < 1 beyond it, both methods", sides);
    report_.expect(once.empty(), "polyaxial: the margin changes sign once along each path", once);
  }

  // "" when the margin along (s3 + u, s3 + b u, s3), u in (0, 4 t scale],
  // is negative before the crossing and positive after it.
  std::string sign_changes(double s3, double b, double t) const {
    for (int i = 1; i <= 40; ++i) {
      const double fraction = 0.1 * i;
      if (std::abs(fraction - 1.0) < 0.05) continue;
      const double reach = fraction * t * scale_;
      const double m = envelope_.failure_margin(s3 + reach, s3 + b * reach, s3);
      if ((fraction < 1.0) != (m < 0.0))
        return "failure_margin" + state(s3 + reach, s3 + b * reach, s3) + " = " + number(m) +
               " at " + number(fraction) + " of the way to the crossing";
    }
    return {};
  }

  const PolyaxialEnvelope& envelope_;
  PrincipalMargin margin_;
  double scale_;
  Report& report_;
  std::vector<double> sigma3_;
};

}  // namespace

void check_polyaxial_envelope(const PolyaxialEnvelope& envelope, double scale, Report& report) {
  PolyaxialChecks(envelope, scale, report).run();
}

}  // namespace adit::core::conformance
