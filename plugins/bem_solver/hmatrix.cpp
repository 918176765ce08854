#include "hmatrix.h"

#include "parallel.h"

#include <algorithm>
#include <thread>

namespace adit::bem {

Eigen::Index HBlock::rank() const {
  if (!low_rank) return 0;
  return is_single() ? u_single.cols() : factors.rank();
}

std::size_t HBlock::entries() const {
  if (is_single()) return dense_single.size() + u_single.size() + v_single.size();
  return low_rank ? factors.U.size() + factors.V.size() : dense.size();
}

std::size_t HBlock::bytes() const {
  return entries() * (is_single() ? sizeof(float) : sizeof(double));
}

void HBlock::store_single() {
  if (low_rank) {
    if (factors.rank() == 0) return;
    u_single = factors.U.cast<float>();
    v_single = factors.V.cast<float>();
    factors = {};
  } else {
    dense_single = dense.cast<float>();
    dense = {};
  }
}

HBlock build_block(const StripKernel& kernel, const ClusterTree& rows, const ClusterTree& cols,
                   const BlockLeaf& leaf, double eps, bool recompress_factors) {
  const Cluster& r = rows.clusters[leaf.row];
  const Cluster& c = cols.clusters[leaf.col];
  const Eigen::Index m = r.size() * kernel.row_dofs(), n = c.size() * kernel.col_dofs();
  HBlock b;
  b.row = leaf.row;
  b.col = leaf.col;
  if (leaf.admissible) {
    const Eigen::Index max_rank = (m * n) / (m + n);
    if (cross_approximation(kernel, r, c, eps, max_rank, b.factors)) {
      if (recompress_factors) recompress(b.factors, eps);
      b.low_rank = true;
      return b;
    }
    b.factors = {};
  }
  b.dense.resize(m, n);
  for (std::uint32_t p = r.begin; p < r.end; ++p)
    kernel.row_strip(p, c,
                     b.dense.middleRows(kernel.row_dofs() * (p - r.begin), kernel.row_dofs()));
  return b;
}

Eigen::MatrixXd to_tree_order(const Eigen::MatrixXd& X, const ClusterTree& tree, int dofs) {
  Eigen::MatrixXd Xt(X.rows(), X.cols());
  for (std::size_t p = 0; p < tree.order.size(); ++p)
    Xt.middleRows(dofs * p, dofs) = X.middleRows(dofs * tree.order[p], dofs);
  return Xt;
}

Eigen::MatrixXd from_tree_order(const Eigen::MatrixXd& Xt, const ClusterTree& tree, int dofs) {
  Eigen::MatrixXd X(Xt.rows(), Xt.cols());
  for (std::size_t p = 0; p < tree.order.size(); ++p)
    X.middleRows(dofs * tree.order[p], dofs) = Xt.middleRows(dofs * p, dofs);
  return X;
}

namespace {

// Rows of a product are formed in groups on a fixed grid of this many
// dofs, whatever the threads: a product's rounding depends on how many
// rows it forms at once, so the result does not depend on the thread count.
constexpr Eigen::Index kRowGroup = 384;

// Adds the rows [lo, hi) (tree-order dofs, on the kRowGroup grid) of
// block b times Xt to Yt.
void add_block_rows(const HBlock& b, const Cluster& r, const Cluster& c, int row_dofs, int col_dofs,
                    const Eigen::MatrixXd& Xt, Eigen::Index lo, Eigen::Index hi,
                    Eigen::MatrixXd& Yt) {
  const Eigen::Index r0 = row_dofs * Eigen::Index(r.begin), r1 = row_dofs * Eigen::Index(r.end);
  const Eigen::Index a = std::max(lo, r0), z = std::min(hi, r1);
  if (a >= z || (b.low_rank && b.rank() == 0)) return;
  const auto x = Xt.middleRows(col_dofs * Eigen::Index(c.begin), col_dofs * Eigen::Index(c.size()));
  Eigen::MatrixXd w;  // V^T x of a low-rank block, whole
  if (b.low_rank)
    w = b.is_single() ? Eigen::MatrixXd(b.v_single.transpose().cast<double>() * x)
                      : Eigen::MatrixXd(b.factors.V.transpose() * x);
  for (Eigen::Index g0 = a; g0 < z;) {
    const Eigen::Index g1 = std::min(z, (g0 / kRowGroup + 1) * kRowGroup);
    auto y = Yt.middleRows(g0, g1 - g0);
    const Eigen::Index i0 = g0 - r0, rows = g1 - g0;
    if (b.low_rank && b.is_single())
      y.noalias() += b.u_single.middleRows(i0, rows).cast<double>() * w;
    else if (b.low_rank)
      y.noalias() += b.factors.U.middleRows(i0, rows) * w;
    else if (b.is_single())
      y.noalias() += b.dense_single.middleRows(i0, rows).cast<double>() * x;
    else
      y.noalias() += b.dense.middleRows(i0, rows) * x;
    g0 = g1;
  }
}

}  // namespace

Eigen::MatrixXd HMatrix::apply(const Eigen::MatrixXd& X, int threads) const {
  const Eigen::MatrixXd Xt = to_tree_order(X, cols_, col_dofs_);
  const Eigen::Index m = row_dofs_ * Eigen::Index(rows_.order.size());
  Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(m, X.cols());
  const int t_count = std::max(1, std::min<int>(threads, static_cast<int>(m / 3000) + 1));
  auto run = [&](int t) {
    // Row ranges on the kRowGroup grid.
    const Eigen::Index groups = (m + kRowGroup - 1) / kRowGroup;
    const Eigen::Index lo = std::min(m, kRowGroup * (groups * t / t_count));
    const Eigen::Index hi = std::min(m, kRowGroup * (groups * (t + 1) / t_count));
    for (const HBlock& b : blocks_)
      add_block_rows(b, rows_.clusters[b.row], cols_.clusters[b.col], row_dofs_, col_dofs_, Xt, lo,
                     hi, Yt);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < t_count; ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& th : pool) th.join();
  return from_tree_order(Yt, rows_, row_dofs_);
}

HMatrixFigures HMatrix::figures() const {
  HMatrixFigures f;
  double rank_sum = 0;
  for (const HBlock& b : blocks_) {
    f.bytes += b.bytes();
    f.entries += b.entries();
    if (b.low_rank) {
      ++f.low_rank_blocks;
      rank_sum += b.rank();
      f.max_rank = std::max<int>(f.max_rank, b.rank());
    } else {
      ++f.dense_blocks;
    }
  }
  f.mean_rank = f.low_rank_blocks ? rank_sum / f.low_rank_blocks : 0;
  f.dense_equivalent_bytes = sizeof(double) * double(row_dofs_) * rows_.order.size() *
                             double(col_dofs_) * cols_.order.size();
  return f;
}

HMatrix build_hmatrix(const StripKernel& kernel, const ClusterTree& rows, const ClusterTree& cols,
                      const std::vector<BlockLeaf>& leaves, double eps, int threads,
                      Progress& progress, const std::string& stage) {
  HMatrix h(rows, cols, kernel.row_dofs(), kernel.col_dofs());
  h.blocks().resize(leaves.size());
  parallel_chunks(leaves.size(), threads, progress, stage,
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t k = begin; k < end && !counter.stop; ++k) {
                      h.blocks()[k] = build_block(kernel, rows, cols, leaves[k], eps, true);
                      ++counter.done;
                    }
                  });
  return h;
}

}  // namespace adit::bem
