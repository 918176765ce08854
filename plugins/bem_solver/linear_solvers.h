// Solves H X = B for all far-field basis columns at once: dense LU (one
// factorisation, twelve back-substitutions) or restarted GMRES with a 3x3
// block-Jacobi preconditioner, all right-hand sides iterating in lockstep so
// each step is one matrix-matrix product.
#pragma once

#include "bem_system.h"

#include <string>

namespace adit::bem {

enum class SolveMethod { Automatic, DenseLU, Gmres };

struct SolveOptions {
  SolveMethod method = SolveMethod::Automatic;
  std::size_t lu_max_nodes = 1500;  // automatic choice: LU up to this size
  double tolerance = 1e-8;          // relative residual, GMRES
  int max_iterations = 1000;        // GMRES steps in total
  int restart = 150;
  int threads = 1;
};

struct SolveReport {
  std::string method;
  int iterations = 0;    // GMRES steps of the slowest column; 0 for LU
  double residual = 0;   // max over columns of |B - H X| / |B|
};

// Memory of the dense path: the matrix (72 N^2 bytes), its LU copy, or the
// GMRES Krylov bases of all twelve right-hand sides.
double dense_solver_bytes(std::size_t nodes, bool lu, int restart);

// The message for a GMRES run that stopped short of the tolerance.
[[noreturn]] void throw_not_converged(const SolveReport& report, double tolerance);

// Throws adit::Error when GMRES does not reach the tolerance, Cancelled on cancel.
Eigen::MatrixXd solve_system(const BemSystem& system, const SolveOptions& options, Progress& progress,
                             SolveReport& report);

}  // namespace adit::bem
