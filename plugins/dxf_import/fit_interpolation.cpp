#include "fit_interpolation.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::dxf {

namespace {

double distance(Vec3 a, Vec3 b) { return std::sqrt(dot(a - b, a - b)); }

// The p + 1 non-zero basis functions N_{span-p..span, p}(u) (The NURBS Book, A2.2).
std::vector<double> basis(const std::vector<double>& t, std::size_t span, double u, std::size_t p) {
  std::vector<double> n(p + 1, 0.0), left(p + 1), right(p + 1);
  n[0] = 1;
  for (std::size_t j = 1; j <= p; ++j) {
    left[j] = u - t[span + 1 - j];
    right[j] = t[span + j] - u;
    double saved = 0;
    for (std::size_t r = 0; r < j; ++r) {
      const double temp = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
  return n;
}

}  // namespace

std::string fit_problem(const std::vector<Vec3>& fit, int degree) {
  // The band of the system takes 2 p + 1 numbers a fit point: a small cap
  // keeps memory within a few times the file's size.
  if (degree < 1 || degree > kMaxFitDegree)
    return "degree " + std::to_string(degree) + " of a spline through fit points is not between 1 and " +
           std::to_string(kMaxFitDegree);
  std::size_t distinct = fit.empty() ? 0 : 1;
  for (std::size_t i = 1; i < fit.size(); ++i)
    if (!(fit[i] == fit[i - 1])) ++distinct;
  if (distinct != fit.size() || fit.size() < 2)
    return "fit points must be at least 2, with no point repeating the one before";
  return "";
}

NurbsCurve interpolate_fit_points(const std::vector<Vec3>& fit, int degree) {
  const std::size_t m = fit.size() - 1;  // points Q_0..Q_m
  const std::size_t p = std::min<std::size_t>(static_cast<std::size_t>(degree), m);
  // Chord-length parameters in [0, 1].
  std::vector<double> u(m + 1, 0.0);
  double total = 0;
  for (std::size_t k = 1; k <= m; ++k) total += distance(fit[k], fit[k - 1]);
  for (std::size_t k = 1; k <= m; ++k) u[k] = u[k - 1] + distance(fit[k], fit[k - 1]) / total;
  u[m] = 1;
  // Clamped knots, interior ones the average of p consecutive parameters.
  NurbsCurve c;
  c.degree = static_cast<int>(p);
  c.knots.assign(m + p + 2, 0.0);
  for (std::size_t j = 0; j <= p; ++j) c.knots[m + 1 + j] = 1;
  for (std::size_t j = 1; j + p <= m; ++j) {
    double sum = 0;
    for (std::size_t i = j; i < j + p; ++i) sum += u[i];
    c.knots[j + p] = sum / static_cast<double>(p);
  }
  // Row k: sum_i N_{i,p}(u_k) P_i = Q_k, non-zero for i in span-p..span.
  // The matrix is totally positive and banded: Gaussian elimination
  // without pivoting is stable and touches only the band.
  const std::size_t size = m + 1, width = 2 * p + 1;  // columns k-p..k+p of row k
  std::vector<double> band(size * width, 0.0);
  auto at = [&](std::size_t row, std::size_t col) -> double& { return band[row * width + (col + p - row)]; };
  for (std::size_t k = 0; k <= m; ++k) {
    std::size_t span = p;
    while (span < m && !(u[k] < c.knots[span + 1])) ++span;
    const std::vector<double> n = basis(c.knots, span, u[k], p);
    for (std::size_t j = 0; j <= p; ++j) {
      const std::size_t col = span - p + j;
      if (col + p >= k && col <= k + p) at(k, col) = n[j];
    }
  }
  // Solved relative to the first point: at mine coordinates (1e6 m) the
  // elimination then works on metres, not on millions of them.
  const Vec3 origin = fit[0];
  std::vector<Vec3> rhs;
  rhs.reserve(size);
  for (const Vec3& q : fit) rhs.push_back(q - origin);
  for (std::size_t k = 0; k < size; ++k) {
    const double pivot = at(k, k);
    if (!(std::abs(pivot) > 1e-300)) throw Error("fit points cannot be interpolated (singular system)");
    for (std::size_t r = k + 1; r < std::min(size, k + p + 1); ++r) {
      const double f = at(r, k) / pivot;
      if (f == 0) continue;
      for (std::size_t col = k; col < std::min(size, k + p + 1); ++col) at(r, col) -= f * at(k, col);
      rhs[r] = rhs[r] - f * rhs[k];
    }
  }
  c.control.assign(size, Vec3{});
  for (std::size_t k = size; k-- > 0;) {
    Vec3 v = rhs[k];
    for (std::size_t col = k + 1; col < std::min(size, k + p + 1); ++col) v = v - at(k, col) * c.control[col];
    c.control[k] = (1.0 / at(k, k)) * v;
  }
  for (Vec3& q : c.control) q = q + origin;
  return c;
}

}  // namespace adit::dxf
