#include "core/strength/principal_margin.h"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace adit::core {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 2^200 times the state's distance from start: no rock is that strong.
constexpr int kDoublings = 200;
constexpr int kBisections = 1400;

PrincipalStresses along(const PrincipalStresses& start, const PrincipalStresses& direction,
                        double t) {
  return {start.sigma1 + t * direction.sigma1, start.sigma2 + t * direction.sigma2,
          start.sigma3 + t * direction.sigma3};
}

// NaN counts as beyond: the search must not stop inside on a criterion that
// breaks its contract there.
bool inside(double margin) {
  return margin < 0.0;
}

bool converged(double a, double b) {
  return b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
}

}  // namespace

const PolyaxialEnvelope* as_polyaxial(const FailureEnvelope& envelope) {
  return dynamic_cast<const PolyaxialEnvelope*>(&envelope);
}

PrincipalMargin::PrincipalMargin(const FailureEnvelope& envelope)
    : envelope_(envelope), polyaxial_(as_polyaxial(envelope)) {}

double PrincipalMargin::operator()(const PrincipalStresses& s) const {
  if (polyaxial_) return polyaxial_->failure_margin(s.sigma1, s.sigma2, s.sigma3);
  const double sigma1_failure = envelope_.sigma1_at_failure(s.sigma3);
  if (std::isnan(sigma1_failure)) return kInfinity;
  return s.sigma1 - sigma1_failure;
}

double path_crossing(const PrincipalMargin& margin, const PrincipalStresses& start,
                     const PrincipalStresses& direction) {
  const double g0 = margin(start);
  if (std::isnan(g0)) return kNaN;
  if (!inside(g0)) return 0.0;
  auto g = [&](double t) { return margin(along(start, direction, t)); };

  double lo = 0.0, g_lo = g0, hi = 1.0, g_hi = g(hi);
  for (int i = 0; i < kDoublings && inside(g_hi); ++i) {
    lo = hi;
    g_lo = g_hi;
    hi *= 2.0;
    g_hi = g(hi);
  }
  if (inside(g_hi)) return kInfinity;

  // Narrow the bracket until the margin is finite at both ends (a bridged
  // sigma3-only envelope is +inf below its tensile limit, -inf where it
  // never fails), keeping inside at lo and not inside at hi.
  // At most kBisections halvings: from 2^200 down past the smallest double,
  // so a bracket closing on t = 0 (a margin NaN all along a path) ends too.
  for (int i = 0; !std::isfinite(g_lo) || !std::isfinite(g_hi); ++i) {
    if (i == kBisections || converged(lo, hi)) return lo + 0.5 * (hi - lo);
    const double mid = lo + 0.5 * (hi - lo);
    const double g_mid = g(mid);
    if (inside(g_mid)) {
      lo = mid;
      g_lo = g_mid;
    } else {
      hi = mid;
      g_hi = g_mid;
    }
  }
  if (g_hi == 0.0) return hi;

  std::uintmax_t iterations = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      g, lo, hi, g_lo, g_hi,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 2),
      iterations);
  return bracket.first + 0.5 * (bracket.second - bracket.first);
}

}  // namespace adit::core
