#include "core/strength/envelope_curve.h"

#include "core/strength/failure_circle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::core {

namespace {

// On the envelope: defined, and a principal stress state (sigma1 >= sigma3).
bool on_envelope(const FailureEnvelope& envelope, double sigma3) {
  const double sigma1 = envelope.sigma1_at_failure(sigma3);
  return !std::isnan(sigma1) && sigma1 >= sigma3;
}

}  // namespace

double tensile_limit(const FailureEnvelope& envelope, double search_depth) {
  if (!on_envelope(envelope, 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // Widen [lo, 0] until lo is off the envelope: on_envelope is true on
  // [limit, inf) for a criterion keeping the SDK contract.
  double hi = 0.0, lo = -1.0;
  while (on_envelope(envelope, lo)) {
    hi = lo;
    if (lo <= -search_depth) return -search_depth;
    lo = std::max(2.0 * lo, -search_depth);
  }
  for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::abs(lo); ++i) {
    const double mid = lo + 0.5 * (hi - lo);
    (on_envelope(envelope, mid) ? hi : lo) = mid;
  }
  return hi;
}

EnvelopeCurve envelope_curve(const FailureEnvelope& envelope, double sigma3_max, int samples) {
  EnvelopeCurve curve;
  const double start = std::max(tensile_limit(envelope, std::abs(sigma3_max)), -std::abs(sigma3_max));
  if (std::isnan(start) || samples < 2 || !(sigma3_max > start)) return curve;
  for (int i = 0; i < samples; ++i) {
    const double sigma3 = start + (sigma3_max - start) * i / (samples - 1);
    curve.sigma3.push_back(sigma3);
    curve.sigma1.push_back(envelope.sigma1_at_failure(sigma3));
  }
  return curve;
}

MohrCircles mohr_circles(const FailureEnvelope& envelope, double sigma1, double sigma3) {
  if (sigma1 < sigma3) std::swap(sigma1, sigma3);
  MohrCircles circles;
  circles.centre = 0.5 * (sigma1 + sigma3);
  circles.radius = 0.5 * (sigma1 - sigma3);
  circles.failure_radius = failure_circle_radius(envelope, circles.centre);
  return circles;
}

}  // namespace adit::core
