#include "triangle_quadrature.h"

#include <adit/error.h>

#include <cmath>

namespace adit::bem {

const std::vector<TrianglePoint>& triangle_rule_1() {
  static const std::vector<TrianglePoint> rule{{{1.0 / 3, 1.0 / 3, 1.0 / 3}, 1.0}};
  return rule;
}

const std::vector<TrianglePoint>& triangle_rule_3() {
  static const std::vector<TrianglePoint> rule{{{2.0 / 3, 1.0 / 6, 1.0 / 6}, 1.0 / 3},
                                               {{1.0 / 6, 2.0 / 3, 1.0 / 6}, 1.0 / 3},
                                               {{1.0 / 6, 1.0 / 6, 2.0 / 3}, 1.0 / 3}};
  return rule;
}

// Radon's 7-point rule, degree 5.
const std::vector<TrianglePoint>& triangle_rule_7() {
  static const std::vector<TrianglePoint> rule = [] {
    const double s = std::sqrt(15.0);
    const double a = (6.0 - s) / 21.0, wa = (155.0 - s) / 1200.0;
    const double b = (6.0 + s) / 21.0, wb = (155.0 + s) / 1200.0;
    return std::vector<TrianglePoint>{{{1.0 / 3, 1.0 / 3, 1.0 / 3}, 9.0 / 40.0},
                                      {{a, a, 1 - 2 * a}, wa},
                                      {{a, 1 - 2 * a, a}, wa},
                                      {{1 - 2 * a, a, a}, wa},
                                      {{b, b, 1 - 2 * b}, wb},
                                      {{b, 1 - 2 * b, b}, wb},
                                      {{1 - 2 * b, b, b}, wb}};
  }();
  return rule;
}

std::vector<LinePoint> gauss_legendre_01(int n) {
  if (n < 1 || n > 64) throw Error("Gauss-Legendre order must be 1..64, got " + std::to_string(n));
  const double pi = 3.14159265358979323846;
  std::vector<LinePoint> points(n);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like initial guess.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    points[i] = {0.5 * (1.0 - x), 1.0 / ((1.0 - x * x) * dp * dp)};  // weight on [0,1] = 2/(..)/2
  }
  return points;
}

std::vector<TrianglePoint> duffy_rule(int points_per_direction) {
  const std::vector<LinePoint> line = gauss_legendre_01(points_per_direction);
  std::vector<TrianglePoint> rule;
  rule.reserve(line.size() * line.size());
  for (const LinePoint& pu : line)
    for (const LinePoint& pv : line)
      rule.push_back({{1.0 - pu.x, pu.x * (1.0 - pv.x), pu.x * pv.x}, 2.0 * pu.x * pu.weight * pv.weight});
  return rule;
}

}  // namespace adit::bem
