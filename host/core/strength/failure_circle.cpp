#include "core/strength/failure_circle.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace adit::core {

namespace {

// Signed distance, in sigma1, of the circle of radius s at mean p from the
// envelope: positive inside (not yet at failure), negative beyond.
double circle_margin(const FailureEnvelope& envelope, double p, double s) {
  return envelope.sigma1_at_failure(p - s) - (p + s);
}

// True when [a, b] is as narrow as doubles allow around its ends.
bool converged(double a, double b) {
  return b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}

}  // namespace

double failure_circle_radius(const FailureEnvelope& envelope, double p) {
  if (std::isnan(p)) return std::numeric_limits<double>::quiet_NaN();
  if (std::optional<double> closed = envelope.max_shear_at_mean(p)) return std::max(*closed, 0.0);
  return failure_circle_radius_numerical(envelope, p);
}

double failure_circle_radius_numerical(const FailureEnvelope& envelope, double p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(p)) return nan;
  const double g0 = circle_margin(envelope, p, 0.0);
  // f(p) NaN: p lies below the envelope's tensile limit.
  if (std::isnan(g0) || g0 <= 0.0) return 0.0;
  if (std::isinf(g0)) return std::numeric_limits<double>::infinity();

  // For non-decreasing f, g(g0) = f(2p - f(p)) - f(p) <= 0: [0, g0] brackets
  // the root. A criterion breaking monotonicity gets a few doublings.
  double lo = 0.0, g_lo = g0;
  double hi = g0, g_hi = circle_margin(envelope, p, hi);
  for (int i = 0; i < 64 && std::isfinite(g_hi) && g_hi > 0.0; ++i) {
    lo = hi;
    g_lo = g_hi;
    hi *= 2.0;
    g_hi = circle_margin(envelope, p, hi);
  }
  if (std::isfinite(g_hi) && g_hi > 0.0) return nan;

  // f undefined at hi (NaN, or infinite where it must be finite): bisect on
  // "defined and inside" until a defined point beyond the envelope turns up,
  // or the end of the envelope is pinned down.
  // Capped: at p exactly on a cutoff the bracket closes on S = 0, where the
  // relative test never holds.
  for (int i = 0; !std::isfinite(g_hi); ++i) {
    if (i == 1400 || converged(lo, hi)) return lo;
    const double mid = lo + 0.5 * (hi - lo);
    const double g_mid = circle_margin(envelope, p, mid);
    if (!std::isfinite(g_mid) || g_mid <= 0.0) {
      hi = mid;
      g_hi = g_mid;
    } else {
      lo = mid;
      g_lo = g_mid;
    }
  }
  if (g_hi == 0.0) return hi;

  auto g = [&](double s) { return circle_margin(envelope, p, s); };
  std::uintmax_t iterations = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      g, lo, hi, g_lo, g_hi,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 2), iterations);
  return bracket.first + 0.5 * (bracket.second - bracket.first);
}

}  // namespace adit::core
