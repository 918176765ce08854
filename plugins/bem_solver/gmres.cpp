#include "gmres.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace adit::bem {

namespace {

// One restarted-GMRES column (right preconditioning: A M^-1 y = b, x = M^-1 y).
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

double max_relative_residual(const Eigen::MatrixXd& R, const std::vector<GmresColumn>& cols) {
  double worst = 0;
  for (const GmresColumn& c : cols) {
    const double r = R.col(c.index).norm();
    worst = std::max(worst, c.b_norm > 0 ? r / c.b_norm : r);
  }
  return worst;
}

}  // namespace

Eigen::MatrixXd gmres(const GmresProblem& p, const Eigen::MatrixXd& B, const GmresSettings& o, Progress& progress,
                      GmresOutcome& outcome) {
  const Eigen::Index n = B.rows();
  const int m = std::max(5, o.restart);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, B.cols());
  std::vector<GmresColumn> cols(B.cols());
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    cols[j].index = static_cast<int>(j);
    cols[j].b_norm = B.col(j).norm();
    cols[j].done = cols[j].b_norm == 0;
  }
  Eigen::MatrixXd R = B;  // residuals at the start of a cycle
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
      for (std::size_t q = 0; q < running.size(); ++q) p.precondition(running[q]->V.back(), Z.col(q));
      const Eigen::MatrixXd W = p.multiply(Z);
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
      progress.report(fraction, o.stage);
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
      p.precondition(v, z);
      X.col(c->index) += z;
      c->V.clear();
    }
    R = B - p.multiply(X);
    for (GmresColumn* c : active)
      if (R.col(c->index).norm() <= o.tolerance * c->b_norm * 1.0001) c->done = true;
  }
  outcome.residual = max_relative_residual(R, cols);
  outcome.iterations = 0;
  outcome.converged = true;
  for (const GmresColumn& c : cols) {
    outcome.iterations = std::max(outcome.iterations, c.steps);
    outcome.converged = outcome.converged && c.done;
  }
  return X;
}

}  // namespace adit::bem
