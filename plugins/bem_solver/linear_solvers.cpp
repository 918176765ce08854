#include "linear_solvers.h"

#include "far_field_basis.h"
#include "gmres.h"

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

Eigen::MatrixXd solve_gmres(const BemSystem& s, const SolveOptions& o, Progress& progress, SolveReport& report) {
  const std::vector<Eigen::Matrix3d> inv = block_jacobi(s.H);
  GmresProblem problem;
  problem.multiply = [&](const Eigen::MatrixXd& Z) { return multiply(s.H, Z, o.threads); };
  problem.precondition = [&](const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> out) {
    apply_preconditioner(inv, v, out);
  };
  GmresSettings settings;
  settings.tolerance = o.tolerance;
  settings.max_iterations = o.max_iterations;
  settings.restart = o.restart;
  settings.stage = "solving (GMRES + block Jacobi)";
  GmresOutcome outcome;
  Eigen::MatrixXd X = gmres(problem, s.rhs, settings, progress, outcome);
  const std::vector<double> res = relative_residuals(s.H, X, s.rhs, o.threads);
  report.method = "GMRES + block Jacobi";
  report.residual = *std::max_element(res.begin(), res.end());
  report.iterations = outcome.iterations;
  if (!outcome.converged) throw_not_converged(report, o.tolerance);
  return X;
}

}  // namespace

double dense_solver_bytes(std::size_t nodes, bool lu, int restart) {
  const double n_dof = 3.0 * nodes, matrix = 8.0 * n_dof * n_dof;
  return lu ? 2 * matrix : matrix + 8.0 * (restart + 3) * n_dof * kBasisCount;
}

void throw_not_converged(const SolveReport& report, double tolerance) {
  std::ostringstream msg;
  msg << "GMRES did not converge: relative residual " << report.residual << " after " << report.iterations
      << " iterations (tolerance " << tolerance
      << "); raise max_iterations or check the mesh (closed, outward normals, no intersections)";
  throw Error(msg.str());
}

Eigen::MatrixXd solve_system(const BemSystem& system, const SolveOptions& options, Progress& progress,
                             SolveReport& report) {
  const std::size_t nodes = system.H.rows() / 3;
  const bool use_lu = options.method == SolveMethod::DenseLU ||
                      (options.method == SolveMethod::Automatic && nodes <= options.lu_max_nodes);
  return use_lu ? solve_lu(system, progress, report, options.threads) : solve_gmres(system, options, progress, report);
}

}  // namespace adit::bem
