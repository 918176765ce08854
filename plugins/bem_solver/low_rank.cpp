#include "low_rank.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace adit::bem {

namespace {

// Residual strips of the block: all rows of one row entity, or all columns
// of one column entity, minus the crosses found so far. The crosses are
// kept side by side in two matrices, so taking them off a strip is one
// matrix product rather than one pass over the strip per cross.
class Residual {
 public:
  Residual(const StripKernel& k, const Cluster& rows, const Cluster& cols)
      : k_(k),
        rows_(rows),
        cols_(cols),
        m_(rows.size() * k.row_dofs()),
        n_(cols.size() * k.col_dofs()) {}

  Eigen::Index rows() const { return m_; }
  Eigen::Index cols() const { return n_; }
  int row_dofs() const { return k_.row_dofs(); }
  int col_dofs() const { return k_.col_dofs(); }
  Eigen::Index rank() const { return rank_; }

  // row_dofs x cols of row entity r.
  Eigen::MatrixXd row_strip(Eigen::Index r) const {
    const int dr = k_.row_dofs();
    Eigen::MatrixXd strip(dr, n_);
    k_.row_strip(rows_.begin + static_cast<std::uint32_t>(r), cols_, strip);
    if (rank_ > 0)
      strip.noalias() -= u_.block(r * dr, 0, dr, rank_) * v_.leftCols(rank_).transpose();
    return strip;
  }

  // rows x col_dofs of column entity c.
  Eigen::MatrixXd col_strip(Eigen::Index c) const {
    const int dc = k_.col_dofs();
    Eigen::MatrixXd strip(m_, dc);
    k_.col_strip(cols_.begin + static_cast<std::uint32_t>(c), rows_, strip);
    if (rank_ > 0)
      strip.noalias() -= u_.leftCols(rank_) * v_.block(c * dc, 0, dc, rank_).transpose();
    return strip;
  }

  // sum over the crosses l so far of (u . u_l)(v . v_l): the cross term of
  // the approximation's squared Frobenius norm when u v^T joins it.
  double overlap(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
    if (rank_ == 0) return 0;
    const Eigen::VectorXd a = u_.leftCols(rank_).transpose() * u;
    const Eigen::VectorXd b = v_.leftCols(rank_).transpose() * v;
    return a.dot(b);
  }

  void push(const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    if (rank_ == u_.cols()) {  // room doubles, so copies stay linear in the rank
      const Eigen::Index room = std::max<Eigen::Index>(8, 2 * rank_);
      u_.conservativeResize(m_, room);
      v_.conservativeResize(n_, room);
    }
    u_.col(rank_) = u;
    v_.col(rank_) = v;
    ++rank_;
  }

  void take(LowRank& out) {
    out.U = u_.leftCols(rank_);
    out.V = v_.leftCols(rank_);
  }

 private:
  const StripKernel& k_;
  const Cluster& rows_;
  const Cluster& cols_;
  Eigen::Index m_, n_;
  Eigen::MatrixXd u_, v_;  // crosses in the first rank_ columns
  Eigen::Index rank_ = 0;
};

// The unused entity whose dofs hold the largest entry of x (entity e owns
// x(e * dofs) .. x(e * dofs + dofs - 1)), or -1.
Eigen::Index argmax_unused(const Eigen::Ref<const Eigen::VectorXd>& x, int dofs,
                           const std::vector<char>& used) {
  Eigen::Index best = -1;
  double value = -1;
  for (Eigen::Index k = 0; k < x.size(); ++k)
    if (!used[k / dofs] && std::fabs(x(k)) > value) value = std::fabs(x(k)), best = k / dofs;
  return best;
}

// The largest entry of a strip per position along it (max over its dofs).
Eigen::VectorXd strip_peaks(const Eigen::MatrixXd& strip, bool rows_along) {
  return rows_along ? Eigen::VectorXd(strip.cwiseAbs().colwise().maxCoeff().transpose())
                    : Eigen::VectorXd(strip.cwiseAbs().rowwise().maxCoeff());
}

Eigen::Index first_unused(const std::vector<char>& used, Eigen::Index from) {
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(used.size()); ++k) {
    const Eigen::Index i = (from + k) % used.size();
    if (!used[i]) return i;
  }
  return -1;
}

}  // namespace

// ACA+ by entity: each step takes the residual strips of one row entity and
// one column entity (every dof of each from one strip evaluation) and
// removes up to min(row_dofs, col_dofs) crosses from them, pivoting fully
// on their small intersection. With one dof per entity this is plain ACA+.
bool cross_approximation(const StripKernel& kernel, const Cluster& rows, const Cluster& cols,
                         double eps, Eigen::Index max_rank, LowRank& out) {
  Residual res(kernel, rows, cols);
  const Eigen::Index m = res.rows(), n = res.cols();
  const int dr = res.row_dofs(), dc = res.col_dofs();
  const Eigen::Index row_entities = m / dr, col_entities = n / dc;
  std::vector<char> used_row(row_entities, 0), used_col(col_entities, 0);
  // Reference strips: their residuals show what the pivots missed.
  Eigen::Index i_ref = row_entities / 2, j_ref = col_entities / 2;
  Eigen::MatrixXd r_ref = res.row_strip(i_ref), c_ref = res.col_strip(j_ref);
  double frob2 = 0;
  int failures = 0;
  while (true) {
    if (res.rank() >= max_rank) return false;
    // Pivot entities where the reference residuals are largest.
    const Eigen::VectorXd r_peaks = strip_peaks(r_ref, true), c_peaks = strip_peaks(c_ref, false);
    const Eigen::Index j_try = argmax_unused(r_peaks, dc, used_col),
                       i_try = argmax_unused(c_peaks, dr, used_row);
    if (i_try < 0 || j_try < 0) break;
    Eigen::MatrixXd R, C;
    Eigen::Index I, J;
    if (c_peaks.segment(i_try * dr, dr).maxCoeff() > r_peaks.segment(j_try * dc, dc).maxCoeff()) {
      I = i_try;
      R = res.row_strip(I);
      J = argmax_unused(strip_peaks(R, true), dc, used_col);
      if (J < 0) break;
      C = res.col_strip(J);
    } else {
      J = j_try;
      C = res.col_strip(J);
      I = argmax_unused(strip_peaks(C, false), dr, used_row);
      if (I < 0) break;
      R = res.row_strip(I);
    }
    used_row[I] = used_col[J] = 1;
    // Crosses through the intersection of the two strips, largest first.
    bool any = false;
    double step2 = 0;  // squared norms of this step's crosses
    std::vector<char> row_done(dr, 0), col_done(dc, 0);
    for (int step = 0; step < std::min(dr, dc); ++step) {
      int a = -1, b = -1;
      double pivot = 0;
      for (int r = 0; r < dr; ++r)
        for (int c = 0; c < dc; ++c)
          if (!row_done[r] && !col_done[c] && std::fabs(R(r, J * dc + c)) > std::fabs(pivot))
            pivot = R(r, J * dc + c), a = r, b = c;
      if (a < 0 || !(std::fabs(pivot) > 1e-300 && std::fabs(pivot) > 1e-15 * std::sqrt(frob2)))
        break;
      row_done[a] = col_done[b] = 1;
      any = true;
      Eigen::VectorXd v = R.row(a).transpose() / pivot;
      Eigen::VectorXd u = C.col(b);
      // ||S_k||_F^2 = ||S_{k-1}||^2 + 2 sum_l (u.u_l)(v.v_l) + |u|^2 |v|^2
      const double cross = res.overlap(u, v);
      const double step_norm = u.norm() * v.norm();
      frob2 = std::max(0.0, frob2 + 2 * cross + step_norm * step_norm);
      step2 += step_norm * step_norm;
      R.noalias() -= u.segment(I * dr, dr) * v.transpose();
      C.noalias() -= u * v.segment(J * dc, dc).transpose();
      r_ref.noalias() -= u.segment(i_ref * dr, dr) * v.transpose();
      c_ref.noalias() -= u * v.segment(j_ref * dc, dc).transpose();
      res.push(u, v);
    }
    if (!any) {
      if (++failures > 3) break;
      continue;
    }
    failures = 0;
    // A used reference is exact now: take a fresh one.
    if (used_row[i_ref]) {
      const Eigen::Index next = first_unused(used_row, i_ref + 1);
      if (next >= 0) i_ref = next, r_ref = res.row_strip(i_ref);
    }
    if (used_col[j_ref]) {
      const Eigen::Index next = first_unused(used_col, j_ref + 1);
      if (next >= 0) j_ref = next, c_ref = res.col_strip(j_ref);
    }
    // This step's crosses, and the references standing for all row
    // (column) entities, small against the approximation so far.
    const double frob = std::sqrt(frob2);
    const bool step_small = std::sqrt(step2) <= eps * frob;
    const bool refs_small = r_ref.norm() * std::sqrt(double(row_entities)) <= eps * frob &&
                            c_ref.norm() * std::sqrt(double(col_entities)) <= eps * frob;
    if (step_small && refs_small) break;
  }
  res.take(out);
  return true;
}

namespace {

// Smallest rank r whose discarded singular values s(r..) hold at most
// eps^2 of the total squared norm.
Eigen::Index truncated_rank(const Eigen::VectorXd& s, double eps) {
  const double total = s.squaredNorm();
  Eigen::Index r = s.size();
  double tail = 0;
  while (r > 0 && tail + s(r - 1) * s(r - 1) <= eps * eps * total) {
    --r;
    tail += s(r) * s(r);
  }
  return r;
}

// Upper triangular R with R^T R = A^T A, from the Cholesky factor of the
// Gram matrix of A's columns scaled to unit length (so only their angles
// set its condition). False when that Gram matrix is too ill-conditioned
// for A R^-1 to be orthonormal to better than about 1e-4.
bool gram_factor(const Eigen::MatrixXd& A, Eigen::MatrixXd& R) {
  const Eigen::VectorXd lengths = A.colwise().norm().transpose();
  if (!(lengths.minCoeff() > 0)) return false;
  const Eigen::MatrixXd unit = A * lengths.cwiseInverse().asDiagonal();
  const Eigen::LLT<Eigen::MatrixXd> llt(unit.transpose() * unit);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd L = llt.matrixL();
  if (!(L.diagonal().minCoeff() > 1e-6)) return false;  // condition of G below 1e12
  R = L.transpose() * lengths.asDiagonal();
  return true;
}

// The block A = U V^T has A^T A = Q_v E Q_v^T with V = Q_v R_v and
// E = R_v (U^T U) R_v^T, a k x k symmetric matrix: its eigenvectors Z give
// A's right singular vectors Q_v Z and its eigenvalues the squared
// singular values. Keeping the leading r, A Q_v Z_r (Q_v Z_r)^T is
// U (R_v^T Z_r) times (V R_v^-1 Z_r)^T, and the discarded part has norm
// sqrt(sum of the discarded eigenvalues) up to Q_v's orthonormality.
// Gram products and a k x k eigensolver instead of two Householder QRs
// and an SVD of the core: about three times faster at far-block ranks
// (an SVD of a 32 x 32 core alone takes 250 us in Eigen).
bool recompress_by_gram(LowRank& b, double eps) {
  Eigen::MatrixXd rv;
  if (!gram_factor(b.V, rv)) return false;
  const Eigen::MatrixXd gu = b.U.transpose() * b.U;
  const Eigen::MatrixXd E = rv * gu * rv.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(E);
  if (eig.info() != Eigen::Success) return false;
  // Singular values, largest first, and the eigenvectors in that order.
  const Eigen::VectorXd s = eig.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
  const Eigen::Index r = truncated_rank(s, eps);
  const Eigen::MatrixXd z = eig.eigenvectors().rightCols(r).rowwise().reverse();
  b.U = b.U * (rv.transpose() * z);
  b.V = b.V * rv.triangularView<Eigen::Upper>().solve(z);
  return true;
}

}  // namespace

void recompress(LowRank& b, double eps) {
  const Eigen::Index k = b.rank();
  if (k == 0) return;
  if (k > b.U.rows() || k > b.V.rows())
    return;  // QR below needs tall factors; such blocks are tiny
  // The eigenvalues resolve singular values down to about 1e-7 of the
  // largest (the square root of rounding): finer tolerances take the QR path.
  if (eps >= 1e-6 && recompress_by_gram(b, eps)) return;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qu(b.U), qv(b.V);
  const Eigen::MatrixXd ru = qu.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rv = qv.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  // Divide and conquer: several times faster than one-sided Jacobi at the
  // ranks of far blocks (30 to 100).
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(ru * rv.transpose(),
                                           Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index r = truncated_rank(s, eps);
  // Q (W_r S_r; 0) by the reflectors, without forming Q.
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(b.U.rows(), r),
                  v = Eigen::MatrixXd::Zero(b.V.rows(), r);
  u.topRows(k) = svd.matrixU().leftCols(r) * s.head(r).asDiagonal();
  v.topRows(k) = svd.matrixV().leftCols(r);
  u.applyOnTheLeft(qu.householderQ());
  v.applyOnTheLeft(qv.householderQ());
  b.U = std::move(u);
  b.V = std::move(v);
}

}  // namespace adit::bem
