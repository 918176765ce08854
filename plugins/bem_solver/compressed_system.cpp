#include "compressed_system.h"

#include "collocation_kernels.h"
#include "far_field_basis.h"
#include "fast_loads.h"
#include "gmres.h"
#include "hmatrix.h"
#include "low_rank.h"
#include "parallel.h"

#include <Eigen/LU>

#include <chrono>
#include <cmath>

namespace adit::bem {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Rank an admissible block is expected to need at relative accuracy eps
// (measured on spheres and openings with eta = 1, see bench/bem).
double expected_rank(double eps) {
  return 3.0 * (4.0 + 1.5 * std::log10(1.0 / eps));
}

double leaf_bytes(const ClusterTree& rows, const ClusterTree& cols, int row_dofs, int col_dofs,
                  const std::vector<BlockLeaf>& leaves, double rank) {
  double words = 0;
  for (const BlockLeaf& l : leaves) {
    const double m = row_dofs * double(rows.clusters[l.row].size()),
                 n = col_dofs * double(cols.clusters[l.col].size());
    words += l.admissible ? std::min(rank * (m + n), m * n) : m * n;
  }
  return 8 * words;
}

// H_ii = I - sum_{j != i} H_ij (exterior domain), from three products with
// the diagonal blocks still zero.
void set_diagonal_from_row_sums(HMatrix& H, int threads) {
  const ClusterTree& nodes = H.rows();
  const Eigen::Index n = 3 * Eigen::Index(nodes.order.size());
  Eigen::MatrixXd ones = Eigen::MatrixXd::Zero(n, 3);
  for (Eigen::Index row = 0; row < n; ++row) ones(row, row % 3) = 1.0;
  const Eigen::MatrixXd sums = H.apply(ones, threads);
  for (HBlock& b : H.blocks()) {
    if (b.row != b.col || b.low_rank) continue;
    const Cluster& c = nodes.clusters[b.row];
    for (std::uint32_t p = c.begin; p < c.end; ++p) {
      const Eigen::Index local = 3 * Eigen::Index(p - c.begin),
                         node = 3 * Eigen::Index(nodes.order[p]);
      b.dense.block<3, 3>(local, local) = Eigen::Matrix3d::Identity() - sums.block<3, 3>(node, 0);
    }
  }
}

// Block Jacobi on the leaf clusters: LU of each dense diagonal block.
struct ClusterJacobi {
  struct Part {
    const Cluster* cluster;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  std::vector<Part> parts;
  const ClusterTree* nodes = nullptr;

  explicit ClusterJacobi(const HMatrix& H) : nodes(&H.rows()) {
    for (const HBlock& b : H.blocks())
      if (b.row == b.col && !b.low_rank)
        parts.push_back({&nodes->clusters[b.row], Eigen::PartialPivLU<Eigen::MatrixXd>(b.dense)});
  }

  void apply(const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> out) const {
    for (const Part& part : parts) {
      const Cluster& c = *part.cluster;
      Eigen::VectorXd local(3 * c.size());
      for (std::uint32_t p = c.begin; p < c.end; ++p)
        local.segment<3>(3 * (p - c.begin)) = v.segment<3>(3 * nodes->order[p]);
      local = part.lu.solve(local);
      for (std::uint32_t p = c.begin; p < c.end; ++p)
        out.segment<3>(3 * nodes->order[p]) = local.segment<3>(3 * (p - c.begin));
    }
  }
};

}  // namespace

CompressedPlan plan_compressed(const BoundaryMesh& mesh, const CompressedOptions& o) {
  CompressedPlan plan;
  std::vector<Box> element_boxes(mesh.elements.size());
  for (std::size_t e = 0; e < mesh.elements.size(); ++e)
    for (std::uint32_t v : mesh.elements[e].nodes) element_boxes[e].add(mesh.nodes[v]);
  // A node's column of H integrates over the elements around it.
  std::vector<Box> node_supports(mesh.nodes.size());
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    node_supports[i].add(mesh.nodes[i]);
    for (std::uint32_t e : mesh.node_elements[i]) node_supports[i].add(element_boxes[e]);
  }
  plan.nodes = build_cluster_tree(mesh.nodes, node_supports, o.leaf_size);
  plan.leaves = build_block_leaves(plan.nodes, plan.nodes, o.eta);
  const double rank = expected_rank(0.25 * o.tolerance);
  const double n_dof = 3.0 * mesh.nodes.size();
  // The ranks are expected from the tolerance on spheres; irregular models
  // (a row of caverns) stored up to 6% more (4.89 GB against 4.62 GB at
  // 23,772 nodes), so the estimate that decides a refusal allows 15% more.
  const double h_bytes = 1.15 * leaf_bytes(plan.nodes, plan.nodes, 3, 3, plan.leaves, rank);
  const double krylov_bytes = 8.0 * (o.restart + 3) * n_dof * kBasisCount;
  double jacobi_bytes = 0;
  for (int leaf : plan.nodes.leaves)
    jacobi_bytes += 8.0 * std::pow(3.0 * plan.nodes.clusters[leaf].size(), 2);
  plan.estimated_bytes = h_bytes + krylov_bytes + jacobi_bytes;
  return plan;
}

Eigen::MatrixXd solve_compressed(const CompressedPlan& plan, const BoundaryMesh& mesh,
                                 const ElasticConstants& elastic,
                                 const QuadratureSettings& quadrature, const CompressedOptions& o,
                                 Progress& progress, SolveReport& report,
                                 CompressedFigures& figures) {
  const auto t0 = std::chrono::steady_clock::now();
  CompressedStages& stages = figures.stages;
  StageClock clock;
  const double block_eps = 0.25 * o.tolerance;
  const CollocationContext context{mesh, elastic, quadrature};
  const TractionKernel h_kernel(context, plan.nodes);
  const ClusterTree& nodes = plan.nodes;
  HMatrix H(nodes, nodes, 3, 3);
  H.blocks().resize(plan.leaves.size());
  std::vector<std::size_t> dense, admissible;
  for (std::size_t k = 0; k < plan.leaves.size(); ++k)
    (plan.leaves[k].admissible ? admissible : dense).push_back(k);
  parallel_chunks(dense.size(), o.threads, progress, "assembling the near field",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t a = begin; a < end && !counter.stop; ++a) {
                      const std::size_t k = dense[a];
                      H.blocks()[k] =
                          build_block(h_kernel, nodes, nodes, plan.leaves[k], block_eps, false);
                      ++counter.done;
                    }
                  });
  stages.near = clock.lap();
  // The far leaves, with the CPU time of the crosses and of their
  // recompression kept apart (per block, summed in block order below).
  std::vector<double> aca_cpu(admissible.size()), recompression_cpu(admissible.size()),
      aca_rank(admissible.size());
  parallel_chunks(admissible.size(), o.threads, progress, "compressing the far field",
                  [&](std::size_t begin, std::size_t end, WorkCounter& counter) {
                    for (std::size_t a = begin; a < end && !counter.stop; ++a) {
                      const double c0 = thread_cpu_seconds();
                      HBlock& b = H.blocks()[admissible[a]];
                      b = build_block(h_kernel, nodes, nodes, plan.leaves[admissible[a]], block_eps,
                                      false);
                      const double c1 = thread_cpu_seconds();
                      if (b.low_rank) {
                        aca_rank[a] = double(b.factors.rank());
                        recompress(b.factors, block_eps);
                      }
                      aca_cpu[a] = c1 - c0;
                      recompression_cpu[a] = thread_cpu_seconds() - c1;
                      ++counter.done;
                    }
                  });
  stages.far = clock.lap();
  std::size_t low_rank = 0;
  for (std::size_t a = 0; a < admissible.size(); ++a) {
    stages.aca_cpu += aca_cpu[a];
    stages.recompression_cpu += recompression_cpu[a];
    stages.aca_mean_rank += aca_rank[a];
    low_rank += H.blocks()[admissible[a]].low_rank;
  }
  if (low_rank) stages.aca_mean_rank /= double(low_rank);
  set_diagonal_from_row_sums(H, o.threads);
  stages.diagonal = clock.lap();
  FastLoadSettings load_settings;
  load_settings.tolerance = block_eps;
  load_settings.eta = o.eta;
  load_settings.leaf_size = o.leaf_size;
  load_settings.threads = o.threads;
  const Eigen::MatrixXd B = fast_loads(mesh, elastic, quadrature, load_settings, progress);
  stages.loads = clock.lap();
  const HMatrixFigures hf = H.figures();
  figures.matrix_bytes = hf.bytes;
  figures.dense_bytes = hf.dense_equivalent_bytes;
  figures.mean_rank = hf.mean_rank;
  figures.max_rank = hf.max_rank;
  figures.low_rank_blocks = hf.low_rank_blocks;
  figures.dense_blocks = hf.dense_blocks;
  figures.assembly_seconds = seconds_since(t0);

  const auto t_solve = std::chrono::steady_clock::now();
  clock.restart();
  const ClusterJacobi jacobi(H);
  stages.preconditioner = clock.lap();
  GmresProblem problem;
  problem.multiply = [&](const Eigen::MatrixXd& Z) {
    const StageClock product_clock;
    Eigen::MatrixXd W = H.apply(Z, o.threads);
    const StageTime t = product_clock.elapsed();
    stages.product.wall += t.wall;
    stages.product.cpu += t.cpu;
    ++stages.products;
    return W;
  };
  problem.precondition = [&](const Eigen::VectorXd& v, Eigen::Ref<Eigen::VectorXd> out) {
    jacobi.apply(v, out);
  };
  GmresSettings settings;
  settings.tolerance = 0.5 * o.tolerance;
  settings.max_iterations = o.max_iterations;
  settings.restart = o.restart;
  settings.stage = "solving (compressed GMRES + cluster block Jacobi)";
  GmresOutcome outcome;
  Eigen::MatrixXd X = gmres(problem, B, settings, progress, outcome);
  stages.gmres = clock.lap();
  figures.solve_seconds = seconds_since(t_solve);
  report.method = "compressed GMRES + cluster block Jacobi";
  report.iterations = outcome.iterations;
  report.residual = outcome.residual;
  if (!outcome.converged) throw_not_converged(report, settings.tolerance);
  return X;
}

}  // namespace adit::bem
