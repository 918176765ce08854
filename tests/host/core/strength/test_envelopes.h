// Envelopes written out in the tests, independent of the shipped plugins, so
// the host's strength factor is checked against formulas derived by hand.
#pragma once

#include <adit/failure_criterion.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::core::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mohr-Coulomb, c = 10 MPa, phi = 30 deg: k = tan^2(60) = 3,
// q = 2 c tan(60) = 20 sqrt(3), apex -c cot(30) = -10 sqrt(3).
// closed_form: offers S_max = c cos(phi) + p sin(phi) = 5 sqrt(3) + p / 2.
// nan_below_apex: NaN beyond the apex (the plugin contract) or, if false,
// the bare line continued below it (a third-party criterion that does not
// follow the contract).
class LinearEnvelope : public FailureEnvelope {
 public:
  LinearEnvelope(bool closed_form, bool nan_below_apex) : closed_form_(closed_form), nan_below_(nan_below_apex) {}
  static double q() { return 20.0 * std::sqrt(3.0); }
  static double apex() { return -10.0 * std::sqrt(3.0); }
  double sigma1_at_failure(double sigma3) const override {
    if (nan_below_ && sigma3 < apex()) return kNaN;
    return q() + 3.0 * sigma3;
  }
  std::optional<double> max_shear_at_mean(double p) const override {
    if (!closed_form_) return std::nullopt;
    return std::max(5.0 * std::sqrt(3.0) + 0.5 * p, 0.0);
  }

 private:
  bool closed_form_, nan_below_;
};

// The same line with a tensile cutoff sigma3 >= -2 MPa, NaN below it and no
// closed form: the failure circle is limited by the cutoff,
// S_max = min(5 sqrt(3) + p / 2, p + 2).
class CutoffEnvelope : public FailureEnvelope {
 public:
  double sigma1_at_failure(double sigma3) const override {
    return sigma3 < -2.0 ? kNaN : LinearEnvelope::q() + 3.0 * sigma3;
  }
};

// Griffith, tensile strength 1 MPa: f = s3 + 4 + 4 sqrt(1 + s3) for s3 >= -1.
// Closed-form failure circle (derived in docs/strength-factor.md):
// S_max = 2 sqrt(p) for p >= 1, p + 1 below.
class GriffithEnvelope : public FailureEnvelope {
 public:
  double sigma1_at_failure(double sigma3) const override {
    return sigma3 < -1.0 ? kNaN : sigma3 + 4.0 + 4.0 * std::sqrt(1.0 + sigma3);
  }
};

// Breaks the contract: f decreases, so no failure circle can be bracketed.
class DecreasingEnvelope : public FailureEnvelope {
 public:
  double sigma1_at_failure(double sigma3) const override { return 100.0 - 5.0 * sigma3 + 3.0 * sigma3 * sigma3; }
};

// Never fails: infinite strength everywhere.
class UnbreakableEnvelope : public FailureEnvelope {
 public:
  double sigma1_at_failure(double) const override { return std::numeric_limits<double>::infinity(); }
};

// A Drucker-Prager cone written out for the tests, sqrt(J2) = alpha I1 + k
// (compression positive), alpha = 0.2, k = 3 MPa: sigma2 matters. Along any
// path start + t d from a hydrostatic start the margin is linear in t,
//   t (sqrt(J2(d)) - alpha I1(d)) - (alpha I1(start) + k),
// so the crossing has the closed form cone_crossing() for the tests' truth.
// Triaxial compression: sigma1f = (k + sigma3 (1/sqrt3 + 2 alpha)) / (1/sqrt3 - alpha).
class ConeEnvelope : public PolyaxialEnvelope {
 public:
  static constexpr double alpha = 0.2, k = 3.0;
  static double apex() { return -k / (3.0 * alpha); }  // sigma3 = -5 MPa
  static double root_j2(double s1, double s2, double s3) {
    return std::sqrt(((s1 - s2) * (s1 - s2) + (s2 - s3) * (s2 - s3) + (s3 - s1) * (s3 - s1)) / 6.0);
  }
  // t at which (h, h, h) + t (d1, d2, d3) meets the cone.
  static double cone_crossing(double h, double d1, double d2, double d3) {
    return (alpha * 3.0 * h + k) / (root_j2(d1, d2, d3) - alpha * (d1 + d2 + d3));
  }
  double sigma1_at_failure(double sigma3) const override {
    if (sigma3 < apex()) return kNaN;
    const double r = 1.0 / std::sqrt(3.0);
    return (k + sigma3 * (r + 2.0 * alpha)) / (r - alpha);
  }
  double failure_margin(double s1, double s2, double s3) const override {
    return root_j2(s1, s2, s3) - alpha * (s1 + s2 + s3) - k;
  }
};

}  // namespace adit::core::test
