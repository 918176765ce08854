#include "linear_solvers.h"

#include <adit/error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>
#include <vector>

namespace adit::bem {

namespace {

// Y = H Z, rows split over threads in fixed blocks (deterministic).
Eigen::MatrixXd multiply(const RowMatrix& H, const Eigen::MatrixXd& Z, int threads) {
  Eigen::MatrixXd Y(H.rows(), Z.cols());
  const Eigen::Index n = H.rows();
  const int t_count = std::max(1, std::min<int>(threads, static_cast<int>(n / 256) + 1));
  std::vector<std::thread> pool;
  auto block = [&](int t) {
    const Eigen::Index begin = n * t / t_count, end = n * (t + 1) / t_count;
    Y.middleRows(begin, end - begin).noalias() = H.middleRows(begin, end - begin) * Z;
  };
  for (int t = 1; t < t_count; ++t) pool.emplace_back(block, t);
  block(0);
  for (std::thread& th : pool) th.join();
  return Y;
}

std::vector<double> relative_residuals(const RowMatrix& H, const Eigen::MatrixXd& X, const Eigen::MatrixXd& B,
                                       int threads) {
  const Eigen::MatrixXd R = B - multiply(H, X, threads);
  std::vector<double> res(B.cols());
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    const double b = B.col(j).norm();
    res[j] = b > 0 ? R.col(j).norm() / b : R.col(j).norm();
  }
  return res;
}

Eigen::MatrixXd solve_lu(const BemSystem& s, Progress& progress, SolveReport& report, int threads) {
  progress.report(0.0, "factorising (dense LU)");
  progress.check();
  const Eigen::PartialPivLU<RowMatrix> lu(s.H);
  progress.check();
  Eigen::MatrixXd X = lu.solve(s.rhs);
  const std::vector<double> res = relative_residuals(s.H, X, s.rhs, threads);
  report.method = "dense LU";
  report.iterations = 0;
  report.residual = *std::max_element(res.begin(), res.end());
  progress.report(1.0, "factorising (dense LU)");
  return X;
}

// Inverses of the 3x3 diagonal blocks of H.
std::vector<Eigen::Matrix3d> block_jacobi(const RowMatrix& H) {
  std::vector<Eigen::Matrix3d> inv(H.rows() / 3);
  for (std::size_t i = 0; i < inv.size(); ++i) {
    const Eigen::Matrix3d block = H.block<3, 3>(3 * i, 3 * i);
    inv[i] = block.inverse();
  }
  return inv;
}

void apply_preconditioner(const std::vector<Eigen::Matrix3d>& inv, const Eigen::VectorXd& v,
                          Eigen::Ref<Eigen::VectorXd> out) {
  for (std::size_t i = 0; i < inv.size(); ++i) out.segment<3>(3 * i) = inv[i] * v.segment<3>(3 * i);
}

// One restarted-GMRES column (right preconditioning: H M^-1 y = b, x = M^-1 y).
struct GmresColumn {
  int index = 0;
  double b_norm = 0;
  bool done = false;
  int steps = 0;
  std::vector<Eigen::VectorXd> V;  // Krylov basis of this cycle
  Eigen::MatrixXd h;               // Hessenberg (restart+1) x restart
  Eigen::VectorXd g, cs, sn;
  int k = 0;                       // Arnoldi steps in this cycle
};

Eigen::MatrixXd solve_gmres(const BemSystem& s, const SolveOptions& o, Progress& progress, SolveReport& report) {
  const Eigen::Index n = s.H.rows();
  const int m = std::max(5, o.restart);
  const std::vector<Eigen::Matrix3d> inv = block_jacobi(s.H);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, s.rhs.cols());
  std::vector<GmresColumn> cols(s.rhs.cols());
  for (Eigen::Index j = 0; j < s.rhs.cols(); ++j) {
    cols[j].index = static_cast<int>(j);
    cols[j].b_norm = s.rhs.col(j).norm();
    cols[j].done = cols[j].b_norm == 0;
  }
  const std::string stage = "solving (GMRES + block Jacobi)";
  Eigen::MatrixXd R = s.rhs;  // residuals at the start of a cycle
  int total_steps = 0;
  while (true) {
    std::vector<GmresColumn*> active;
    for (GmresColumn& c : cols)
      if (!c.done) active.push_back(&c);
    if (active.empty() || total_steps >= o.max_iterations) break;
    for (GmresColumn* c : active) {
      const double beta = R.col(c->index).norm();
      c->V.assign(1, R.col(c->index) / beta);
      c->h = Eigen::MatrixXd::Zero(m + 1, m);
      c->g = Eigen::VectorXd::Zero(m + 1);
      c->g(0) = beta;
      c->cs = Eigen::VectorXd::Zero(m);
      c->sn = Eigen::VectorXd::Zero(m);
      c->k = 0;
    }
    std::vector<GmresColumn*> running = active;
    while (!running.empty() && total_steps < o.max_iterations) {
      Eigen::MatrixXd Z(n, running.size());
      for (std::size_t q = 0; q < running.size(); ++q) apply_preconditioner(inv, running[q]->V.back(), Z.col(q));
      const Eigen::MatrixXd W = multiply(s.H, Z, o.threads);
      ++total_steps;
      std::vector<GmresColumn*> still;
      for (std::size_t q = 0; q < running.size(); ++q) {
        GmresColumn& c = *running[q];
        const int k = c.k;
        Eigen::VectorXd w = W.col(q);
        for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
          c.h(i, k) = c.V[i].dot(w);
          w -= c.h(i, k) * c.V[i];
        }
        c.h(k + 1, k) = w.norm();
        for (int i = 0; i < k; ++i) {  // earlier Givens rotations
          const double t = c.cs(i) * c.h(i, k) + c.sn(i) * c.h(i + 1, k);
          c.h(i + 1, k) = -c.sn(i) * c.h(i, k) + c.cs(i) * c.h(i + 1, k);
          c.h(i, k) = t;
        }
        const double denom = std::hypot(c.h(k, k), c.h(k + 1, k));
        c.cs(k) = denom > 0 ? c.h(k, k) / denom : 1.0;
        c.sn(k) = denom > 0 ? c.h(k + 1, k) / denom : 0.0;
        c.h(k, k) = denom;
        c.h(k + 1, k) = 0;
        c.g(k + 1) = -c.sn(k) * c.g(k);
        c.g(k) = c.cs(k) * c.g(k);
        c.k = k + 1;
        ++c.steps;
        const bool converged = std::fabs(c.g(k + 1)) <= o.tolerance * c.b_norm;
        const double w_norm = w.norm();
        if (!converged && c.k < m && w_norm > 0) {
          c.V.push_back(w / w_norm);
          still.push_back(&c);
        }
      }
      running = std::move(still);
      double worst = 0;
      for (GmresColumn* c : active) worst = std::max(worst, std::fabs(c->g(c->k)) / c->b_norm);
      const double fraction =
          worst > 0 ? std::clamp(std::log(worst) / std::log(o.tolerance), 0.0, 1.0) : 1.0;
      progress.report(fraction, stage);
      progress.check();
    }
    // Update x += M^-1 V y for every column of this cycle.
    for (GmresColumn* c : active) {
      const int k = c->k;
      if (k == 0) continue;
      const Eigen::VectorXd y =
          c->h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(c->g.head(k));
      Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < k; ++i) v += y(i) * c->V[i];
      Eigen::VectorXd z(n);
      apply_preconditioner(inv, v, z);
      X.col(c->index) += z;
      c->V.clear();
    }
    R = s.rhs - multiply(s.H, X, o.threads);
    for (GmresColumn* c : active)
      if (R.col(c->index).norm() <= o.tolerance * c->b_norm * 1.0001) c->done = true;
  }
  const std::vector<double> res = relative_residuals(s.H, X, s.rhs, o.threads);
  report.method = "GMRES + block Jacobi";
  report.residual = *std::max_element(res.begin(), res.end());
  report.iterations = 0;
  for (const GmresColumn& c : cols) report.iterations = std::max(report.iterations, c.steps);
  for (const GmresColumn& c : cols)
    if (!c.done) {
      std::ostringstream msg;
      msg << "GMRES did not converge: relative residual " << report.residual << " after "
          << report.iterations << " iterations (tolerance " << o.tolerance
          << "); raise max_iterations or check the mesh (closed, outward normals, no intersections)";
      throw Error(msg.str());
    }
  return X;
}

}  // namespace

Eigen::MatrixXd solve_system(const BemSystem& system, const SolveOptions& options, Progress& progress,
                             SolveReport& report) {
  const std::size_t nodes = system.H.rows() / 3;
  const bool use_lu = options.method == SolveMethod::DenseLU ||
                      (options.method == SolveMethod::Automatic && nodes <= options.lu_max_nodes);
  return use_lu ? solve_lu(system, progress, report, options.threads) : solve_gmres(system, options, progress, report);
}

}  // namespace adit::bem
