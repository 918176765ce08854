// A hierarchical matrix: the block leaves of two cluster trees, each stored
// dense or as a low-rank product. Vectors are in the entities' own
// numbering (dof entity * dofs + component); the tree order is internal.
#pragma once

#include "cluster_tree.h"
#include "low_rank.h"

#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit::bem {

// Blocks may be stored rounded to single precision: each number is then
// off by at most 2^-24 (6e-8) of itself, while every product is still
// formed in double precision. That is far below the errors the blocks
// already carry (ACA and recompression to the block tolerance, at least
// kSinglePrecisionTolerance when rounding is used, and the quadrature of
// the near field) and halves the memory of H.
constexpr double kSinglePrecisionTolerance = 1e-6;

struct HBlock {
  int row = 0, col = 0;  // clusters
  bool low_rank = false;
  Eigen::MatrixXd dense;  // row dofs x col dofs, when not low rank
  LowRank factors;        // when low rank
  // The same rounded to single precision by store_single() (the double
  // ones are then empty).
  Eigen::MatrixXf dense_single, u_single, v_single;
  bool is_single() const { return dense_single.size() + u_single.size() + v_single.size() > 0; }
  Eigen::Index rank() const;
  std::size_t bytes() const;
  // Numbers stored, whatever their precision: what building and applying
  // the block cost follows.
  std::size_t entries() const;
  void store_single();
};

// Builds one leaf: dense, or ACA+ recompressed to relative accuracy eps
// (dense after all when the rank does not pay).
HBlock build_block(const StripKernel& kernel, const ClusterTree& rows, const ClusterTree& cols,
                   const BlockLeaf& leaf, double eps, bool recompress_factors);

struct HMatrixFigures {
  std::size_t dense_blocks = 0, low_rank_blocks = 0, bytes = 0, entries = 0;
  double dense_equivalent_bytes = 0;
  double mean_rank = 0;
  int max_rank = 0;
};

class HMatrix {
 public:
  HMatrix(const ClusterTree& rows, const ClusterTree& cols, int row_dofs, int col_dofs)
      : rows_(rows), cols_(cols), row_dofs_(row_dofs), col_dofs_(col_dofs) {}

  std::vector<HBlock>& blocks() { return blocks_; }
  const std::vector<HBlock>& blocks() const { return blocks_; }
  const ClusterTree& rows() const { return rows_; }
  const ClusterTree& cols() const { return cols_; }

  // Y = A X. Rows are split over threads in fixed groups; every output row
  // sums its blocks in block order, so the result does not depend on the
  // thread count.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& X, int threads) const;
  HMatrixFigures figures() const;

 private:
  const ClusterTree& rows_;
  const ClusterTree& cols_;
  int row_dofs_, col_dofs_;
  std::vector<HBlock> blocks_;
};

// All leaves built on `threads` threads (deterministic: each leaf alone).
HMatrix build_hmatrix(const StripKernel& kernel, const ClusterTree& rows, const ClusterTree& cols,
                      const std::vector<BlockLeaf>& leaves, double eps, int threads,
                      Progress& progress, const std::string& stage);

// Rows of X (entity numbering) permuted into tree order, and back.
Eigen::MatrixXd to_tree_order(const Eigen::MatrixXd& X, const ClusterTree& tree, int dofs);
Eigen::MatrixXd from_tree_order(const Eigen::MatrixXd& Xt, const ClusterTree& tree, int dofs);

}  // namespace adit::bem
