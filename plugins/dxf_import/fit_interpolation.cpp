#include "fit_interpolation.h"

#include <adit/error.h>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>

namespace adit::dxf {

namespace {

// The unit direction of a tangent, or a zero vector when there is none.
Vec3 direction_of(Vec3 t) {
  const double length = norm(t);
  return length > 0 && std::isfinite(length) ? (1.0 / length) * t : Vec3{};
}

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
  // A small cap on the degree keeps the system's fill (p + 1 numbers a
  // row) within a few times the file's size.
  if (degree < 1 || degree > kMaxFitDegree)
    return "degree " + std::to_string(degree) +
           " of a spline through fit points is not between 1 and " + std::to_string(kMaxFitDegree);
  std::size_t distinct = fit.empty() ? 0 : 1;
  for (std::size_t i = 1; i < fit.size(); ++i)
    if (!(fit[i] == fit[i - 1])) ++distinct;
  if (distinct != fit.size() || fit.size() < 2)
    return "fit points must be at least 2, with no point repeating the one before";
  return "";
}

NurbsCurve interpolate_fit_points(const std::vector<Vec3>& fit, int degree, Vec3 start_tangent,
                                  Vec3 end_tangent) {
  const std::size_t m = fit.size() - 1;  // points Q_0..Q_m
  // Chord-length parameters in [0, 1].
  std::vector<double> u(m + 1, 0.0);
  double total = 0;
  for (std::size_t k = 1; k <= m; ++k) total += distance(fit[k], fit[k - 1]);
  for (std::size_t k = 1; k <= m; ++k) u[k] = u[k - 1] + distance(fit[k], fit[k - 1]) / total;
  u[m] = 1;

  Vec3 d0 = direction_of(start_tangent), d1 = direction_of(end_tangent);
  std::size_t k0 = dot(d0, d0) > 0 ? 1 : 0, k1 = dot(d1, d1) > 0 ? 1 : 0;
  std::size_t p = std::min<std::size_t>(static_cast<std::size_t>(degree), m + k0 + k1);
  if (p < 2) {  // a polyline has no end tangents to set
    k0 = k1 = 0;
    p = std::min<std::size_t>(static_cast<std::size_t>(degree), m);
  }
  const std::size_t n = m + 1 + k0 + k1;  // control points P_0..P_{n-1}

  // Clamped knots; interior ones averages of p consecutive parameters,
  // shifted to the end that has no tangent (eq. 9.8 without tangents,
  // eq. 9.22 with both).
  NurbsCurve c;
  c.degree = static_cast<int>(p);
  c.knots.assign(n + p + 1, 0.0);
  for (std::size_t j = 0; j <= p; ++j) c.knots[n + j] = 1;
  const std::size_t interior = n - p - 1;
  const std::size_t first = k0 + k1 == 0 ? 1 : (k0 == 1 ? 0 : 1);
  for (std::size_t j = 0; j < interior; ++j) {
    double sum = 0;
    for (std::size_t i = first + j; i < first + j + p; ++i) sum += u[std::min(i, m)];
    c.knots[p + 1 + j] = sum / static_cast<double>(p);
  }

  // Rows: C(u_k) = Q_k for every fit point, and C'(0) = D0, C'(1) = D1 as
  // differences of the two end control points. Solved relative to the
  // first point: at mine coordinates (1e6 m) the elimination then works on
  // metres, not on millions of them.
  const Vec3 origin = fit[0];
  const Vec3 start_derivative = total * d0, end_derivative = total * d1;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 3);
  std::size_t row = 0;
  auto set_rhs = [&](std::size_t r, Vec3 v) {
    rhs(Eigen::Index(r), 0) = v.x;
    rhs(Eigen::Index(r), 1) = v.y;
    rhs(Eigen::Index(r), 2) = v.z;
  };
  for (std::size_t k = 0; k <= m; ++k) {
    std::size_t span = p;
    while (span < n - 1 && !(u[k] < c.knots[span + 1])) ++span;
    const std::vector<double> values = basis(c.knots, span, u[k], p);
    for (std::size_t j = 0; j <= p; ++j)
      if (values[j] != 0.0) entries.emplace_back(int(row), int(span - p + j), values[j]);
    set_rhs(row++, fit[k] - origin);
    if (k == 0 && k0) {  // P_1 - P_0 = (t_{p+1} / p) D0
      entries.emplace_back(int(row), 0, -1.0);
      entries.emplace_back(int(row), 1, 1.0);
      set_rhs(row++, (c.knots[p + 1] / double(p)) * start_derivative);
    }
    if (k + 1 == m &&
        k1) {  // P_{n-1} - P_{n-2} = ((1 - t_{n-1}) / p) D1, before the last point's row
      entries.emplace_back(int(row), int(n - 2), -1.0);
      entries.emplace_back(int(row), int(n - 1), 1.0);
      set_rhs(row++, ((1.0 - c.knots[n - 1]) / double(p)) * end_derivative);
    }
  }
  if (m == 0 || row != n)
    throw Error("fit points cannot be interpolated (" + std::to_string(row) + " rows)");
  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success)
    throw Error("fit points cannot be interpolated (singular system)");
  const Eigen::MatrixXd x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite())
    throw Error("fit points cannot be interpolated (singular system)");
  c.control.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    c.control[i] =
        origin + Vec3{x(Eigen::Index(i), 0), x(Eigen::Index(i), 1), x(Eigen::Index(i), 2)};
  return c;
}

}  // namespace adit::dxf
