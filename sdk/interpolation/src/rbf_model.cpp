#include <adit/interpolation/rbf_model.h>

#include <adit/error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdio>
#include <limits>

namespace adit::interpolation {

namespace {
constexpr double kMinReciprocalCondition = 1e-14;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}
}  // namespace

RbfModel RbfModel::fit(RbfKernel kernel, double shape, const std::vector<Vec3>& nodes,
                       const std::vector<double>& values, const std::string& what) {
  const std::size_t n = nodes.size();
  if (n == 0 || values.size() != n) throw Error(what + ": no nodes to fit");
  RbfModel m;
  m.kernel_ = kernel;
  Vec3 lo = nodes[0], hi = nodes[0];
  for (const Vec3& p : nodes) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  m.centre_ = 0.5 * (lo + hi);
  const double extent = distance(lo, hi);
  m.scale_ = extent > 0 ? 1.0 / extent : 1.0;
  m.c2_ = (shape * m.scale_) * (shape * m.scale_);
  m.nodes_.resize(n);
  for (std::size_t i = 0; i < n; ++i) m.nodes_[i] = m.scale_ * (nodes[i] - m.centre_);

  // The linear term needs nodes spanning 3D; otherwise keep the constant.
  Eigen::MatrixXd p(n, 4);
  for (std::size_t i = 0; i < n; ++i) p.row(i) << 1.0, m.nodes_[i].x, m.nodes_[i].y, m.nodes_[i].z;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(p);
  qr.setThreshold(1e-10);
  m.linear_ = n >= 4 && qr.rank() == 4;
  const Eigen::Index terms = m.linear_ ? 4 : 1;

  const Eigen::Index size = static_cast<Eigen::Index>(n) + terms;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      const Vec3 d = m.nodes_[i] - m.nodes_[j];
      a(i, j) = a(j, i) = m.phi(dot(d, d));
    }
    for (Eigen::Index t = 0; t < terms; ++t) a(i, n + t) = a(n + t, i) = p(i, t);
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  for (std::size_t i = 0; i < n; ++i) rhs(i) = values[i];

  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  m.rcond_ = lu.rcond();
  if (!(m.rcond_ >= kMinReciprocalCondition))
    throw Error(what + " of " + std::to_string(n) +
                " points is ill-conditioned (reciprocal condition number " + number(m.rcond_) +
                ", below " + number(kMinReciprocalCondition) +
                "): points nearly coincide or the shape parameter is too large for this spacing; "
                "use a smaller c, thin the data or fit locally");
  const Eigen::VectorXd x = lu.solve(rhs);
  if (!x.allFinite()) throw Error(what + ": the solution is not finite (singular system)");
  m.weights_.assign(x.data(), x.data() + n);
  for (Eigen::Index t = 0; t < terms; ++t) m.poly_[t] = x(n + t);
  return m;
}

}  // namespace adit::interpolation
