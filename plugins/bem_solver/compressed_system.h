// The collocation system solved without forming it: H as a hierarchical
// matrix (ACA+ far field, dense near field with the dense path's
// quadrature), the right-hand sides by fast_loads() (the same rules near
// the nodes, Chebyshev interpolation between far clusters), and GMRES
// preconditioned by block Jacobi on the leaf clusters. One tolerance drives
// ACA, recompression, the loads and GMRES.
#pragma once

#include "bem_system.h"
#include "cluster_tree.h"
#include "linear_solvers.h"
#include "stage_clock.h"

namespace adit::bem {

struct CompressedOptions {
  double tolerance =
      1e-5;          // relative; ACA and recompression use tolerance / 4, GMRES tolerance / 2
  double eta = 1.0;  // admissibility: min(diam) <= eta * dist
  std::size_t leaf_size = 32;  // nodes (elements) per leaf cluster at most
  int threads = 1;
  int max_iterations = 1000;
  int restart = 60;
};

// The cluster trees and block leaves, and the memory the solve will take,
// estimated before anything large is allocated (a sample of the far
// blocks is built for their ranks: about 1% of the far field's time).
struct CompressedPlan {
  ClusterTree nodes;
  std::vector<BlockLeaf> leaves;
  double matrix_bytes = 0;    // H, from the ranks of a sample of its far blocks
  double matrix_entries = 0;  // the numbers behind matrix_bytes, whatever their precision
  // Blocks other than the diagonal ones stored in single precision
  // (hmatrix.h): when the block tolerance, a quarter of the user's, is at
  // least 1e-6.
  bool single_precision = false;
  double estimated_bytes = 0;  // H, the Krylov basis and the block Jacobi factors
};

CompressedPlan plan_compressed(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const QuadratureSettings& quadrature,
                               const CompressedOptions& options);

// Where the time of a compressed solve goes, stage by stage.
struct CompressedStages {
  StageTime near;  // dense near-field leaves of H
  StageTime far;   // ACA and recompression of the far leaves
  // Parts of `far`: thread CPU summed over the blocks; mean rank of the
  // crosses before recompression.
  double aca_cpu = 0, recompression_cpu = 0, aca_mean_rank = 0;
  // Sum over the far blocks of their row and column nodes: what the far
  // field's cost and storage follow (N times the block tree's levels).
  double far_span = 0;
  StageTime diagonal;        // H_ii from the row sums
  StageTime loads;           // the right-hand sides (fast_loads.h)
  StageTime preconditioner;  // LU of the diagonal leaves
  StageTime gmres;           // the iterations, products included
  int products = 0;          // products of H (all running columns at once)
  StageTime product;         // their total
};

struct CompressedFigures {
  double matrix_bytes = 0, dense_bytes = 0;  // stored H, and H dense
  double matrix_entries = 0;                 // numbers stored in H
  double mean_rank = 0;
  int max_rank = 0;
  std::size_t low_rank_blocks = 0, dense_blocks = 0;
  double assembly_seconds = 0, solve_seconds = 0;
  double estimated_bytes = 0;         // the plan's estimate, for comparison
  double estimated_matrix_bytes = 0;  // its part for H (against matrix_bytes)
  CompressedStages stages;
};

// Solution X (3N x 12) of H X = B; fills report (method, iterations,
// residual) and figures. Throws like solve_system().
Eigen::MatrixXd solve_compressed(const CompressedPlan& plan, const BoundaryMesh& mesh,
                                 const ElasticConstants& elastic,
                                 const QuadratureSettings& quadrature,
                                 const CompressedOptions& options, Progress& progress,
                                 SolveReport& report, CompressedFigures& figures);

}  // namespace adit::bem
