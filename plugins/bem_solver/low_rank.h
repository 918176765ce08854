// Low-rank approximation of admissible blocks: adaptive cross
// approximation with partial pivoting and reference row/column (ACA+,
// Grasedyck), then recompression to the tolerance from the factors' Gram
// matrices and a small symmetric eigenproblem (Householder QR of both
// factors and an SVD of the core when a Gram matrix is too ill-conditioned).
// Block ~ U V^T.
#pragma once

#include "strip_kernel.h"

namespace adit::bem {

struct LowRank {
  Eigen::MatrixXd U, V;  // (rows x k), (cols x k)
  Eigen::Index rank() const { return U.cols(); }
};

// Relative Frobenius accuracy eps. Returns false when the rank would pass
// max_rank (the block is then cheaper dense).
bool cross_approximation(const StripKernel& kernel, const Cluster& rows, const Cluster& cols, double eps,
                         Eigen::Index max_rank, LowRank& out);

// Truncates to the smallest rank keeping the relative Frobenius error <= eps.
void recompress(LowRank& block, double eps);

}  // namespace adit::bem
