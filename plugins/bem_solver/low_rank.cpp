#include "low_rank.h"

#include <Eigen/Dense>

#include <cmath>
#include <unordered_map>
#include <vector>

namespace adit::bem {

namespace {

// Residual rows and columns of the block, each computed from the kernel's
// strips (one strip serves all dofs of its entity).
class Residual {
 public:
  Residual(const StripKernel& k, const Cluster& rows, const Cluster& cols)
      : k_(k), rows_(rows), cols_(cols), m_(rows.size() * k.row_dofs()), n_(cols.size() * k.col_dofs()) {}

  Eigen::Index rows() const { return m_; }
  Eigen::Index cols() const { return n_; }

  Eigen::VectorXd row(Eigen::Index I) {
    const std::uint32_t entity = static_cast<std::uint32_t>(I / k_.row_dofs());
    auto it = row_strips_.find(entity);
    if (it == row_strips_.end()) {
      Eigen::MatrixXd strip(k_.row_dofs(), n_);
      k_.row_strip(rows_.begin + entity, cols_, strip);
      it = row_strips_.emplace(entity, std::move(strip)).first;
    }
    Eigen::VectorXd r = it->second.row(I % k_.row_dofs()).transpose();
    for (std::size_t l = 0; l < u_.size(); ++l) r -= u_[l](I) * v_[l];
    return r;
  }

  Eigen::VectorXd col(Eigen::Index J) {
    const std::uint32_t entity = static_cast<std::uint32_t>(J / k_.col_dofs());
    auto it = col_strips_.find(entity);
    if (it == col_strips_.end()) {
      Eigen::MatrixXd strip(m_, k_.col_dofs());
      k_.col_strip(cols_.begin + entity, rows_, strip);
      it = col_strips_.emplace(entity, std::move(strip)).first;
    }
    Eigen::VectorXd c = it->second.col(J % k_.col_dofs());
    for (std::size_t l = 0; l < u_.size(); ++l) c -= v_[l](J) * u_[l];
    return c;
  }

  void push(Eigen::VectorXd u, Eigen::VectorXd v) {
    u_.push_back(std::move(u));
    v_.push_back(std::move(v));
  }
  const std::vector<Eigen::VectorXd>& u() const { return u_; }
  const std::vector<Eigen::VectorXd>& v() const { return v_; }

 private:
  const StripKernel& k_;
  const Cluster& rows_;
  const Cluster& cols_;
  Eigen::Index m_, n_;
  std::unordered_map<std::uint32_t, Eigen::MatrixXd> row_strips_, col_strips_;
  std::vector<Eigen::VectorXd> u_, v_;
};

Eigen::Index argmax_unused(const Eigen::VectorXd& x, const std::vector<char>& used) {
  Eigen::Index best = -1;
  double value = -1;
  for (Eigen::Index k = 0; k < x.size(); ++k)
    if (!used[k] && std::fabs(x(k)) > value) value = std::fabs(x(k)), best = k;
  return best;
}

Eigen::Index first_unused(const std::vector<char>& used, Eigen::Index from) {
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(used.size()); ++k) {
    const Eigen::Index i = (from + k) % used.size();
    if (!used[i]) return i;
  }
  return -1;
}

}  // namespace

bool cross_approximation(const StripKernel& kernel, const Cluster& rows, const Cluster& cols, double eps,
                         Eigen::Index max_rank, LowRank& out) {
  Residual res(kernel, rows, cols);
  const Eigen::Index m = res.rows(), n = res.cols();
  std::vector<char> used_row(m, 0), used_col(n, 0);
  // Reference row and column: their residuals show what the pivots missed.
  Eigen::Index i_ref = m / 2, j_ref = n / 2;
  Eigen::VectorXd r_ref = res.row(i_ref), c_ref = res.col(j_ref);
  double frob2 = 0;
  int failures = 0;
  while (true) {
    if (static_cast<Eigen::Index>(res.u().size()) >= max_rank) return false;
    // Pivot where the reference residuals are largest.
    const Eigen::Index j_try = argmax_unused(r_ref, used_col), i_try = argmax_unused(c_ref, used_row);
    if (i_try < 0 || j_try < 0) break;
    Eigen::VectorXd row, col;
    Eigen::Index i_star, j_star;
    if (std::fabs(c_ref(i_try)) > std::fabs(r_ref(j_try))) {
      i_star = i_try;
      row = res.row(i_star);
      j_star = argmax_unused(row, used_col);
      if (j_star < 0) break;
      col = res.col(j_star);
    } else {
      j_star = j_try;
      col = res.col(j_star);
      i_star = argmax_unused(col, used_row);
      if (i_star < 0) break;
      row = res.row(i_star);
    }
    used_row[i_star] = used_col[j_star] = 1;
    const double pivot = row(j_star);
    if (!(std::fabs(pivot) > 1e-300 && std::fabs(pivot) > 1e-15 * std::sqrt(frob2))) {
      if (++failures > 3) break;
      continue;
    }
    failures = 0;
    Eigen::VectorXd v = row / pivot;
    Eigen::VectorXd& u = col;
    // ||S_k||_F^2 = ||S_{k-1}||^2 + 2 sum_l (u.u_l)(v.v_l) + |u|^2 |v|^2
    double cross = 0;
    for (std::size_t l = 0; l < res.u().size(); ++l) cross += u.dot(res.u()[l]) * v.dot(res.v()[l]);
    const double step = u.norm() * v.norm();
    frob2 = std::max(0.0, frob2 + 2 * cross + step * step);
    r_ref -= u(i_ref) * v;
    c_ref -= v(j_ref) * u;
    res.push(std::move(u), std::move(v));
    // A used reference is exact now: take a fresh one.
    if (used_row[i_ref]) {
      const Eigen::Index next = first_unused(used_row, i_ref + 1);
      if (next >= 0) i_ref = next, r_ref = res.row(i_ref);
    }
    if (used_col[j_ref]) {
      const Eigen::Index next = first_unused(used_col, j_ref + 1);
      if (next >= 0) j_ref = next, c_ref = res.col(j_ref);
    }
    const double frob = std::sqrt(frob2);
    const bool step_small = step <= eps * frob;
    // A reference row stands for m rows, a reference column for n columns.
    const bool refs_small = r_ref.norm() * std::sqrt(double(m)) <= eps * frob &&
                            c_ref.norm() * std::sqrt(double(n)) <= eps * frob;
    if (step_small && refs_small) break;
  }
  const Eigen::Index k = static_cast<Eigen::Index>(res.u().size());
  out.U.resize(m, k);
  out.V.resize(n, k);
  for (Eigen::Index l = 0; l < k; ++l) {
    out.U.col(l) = res.u()[l];
    out.V.col(l) = res.v()[l];
  }
  return true;
}

void recompress(LowRank& b, double eps) {
  const Eigen::Index k = b.rank();
  if (k == 0) return;
  if (k > b.U.rows() || k > b.V.rows()) return;  // QR below needs tall factors; such blocks are tiny
  const Eigen::HouseholderQR<Eigen::MatrixXd> qu(b.U), qv(b.V);
  const Eigen::MatrixXd ru = qu.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rv = qv.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ru * rv.transpose(), Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double total = s.squaredNorm();
  Eigen::Index r = k;
  double tail = 0;
  while (r > 0 && tail + s(r - 1) * s(r - 1) <= eps * eps * total) {
    --r;
    tail += s(r) * s(r);
  }
  const Eigen::MatrixXd Qu = qu.householderQ() * Eigen::MatrixXd::Identity(b.U.rows(), k);
  const Eigen::MatrixXd Qv = qv.householderQ() * Eigen::MatrixXd::Identity(b.V.rows(), k);
  b.U = Qu * (svd.matrixU().leftCols(r) * s.head(r).asDiagonal());
  b.V = Qv * svd.matrixV().leftCols(r);
}

}  // namespace adit::bem
