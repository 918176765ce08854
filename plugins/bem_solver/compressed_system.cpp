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

// Size class of a far block: log2 of its larger cluster.
int size_class(const ClusterTree& tree, const BlockLeaf& l) {
  const std::size_t n = std::max(tree.clusters[l.row].size(), tree.clusters[l.col].size());
  int c = 0;
  while ((std::size_t(2) << c) <= n) ++c;
  return c;
}

// What ACA + recompression reach on a sample of the far blocks of each
// size class (every k-th of the class, about 16 a class): the ranks depend
// on the geometry (22 on a sphere, 60 between the faces of a block of
// stopes at 1e-5) more than on the tolerance alone.
struct FarClassSample {
  double entries_per_span = 0;  // stored per row + column of the low-rank samples
  double dense_share = 0;       // of the samples whose rank did not pay
};

std::vector<FarClassSample> sample_far_classes(const ClusterTree& nodes,
                                               const std::vector<BlockLeaf>& leaves,
                                               const StripKernel& kernel, double eps) {
  constexpr std::size_t kSamplesPerClass = 16;
  std::vector<std::vector<std::size_t>> by_class;
  for (std::size_t k = 0; k < leaves.size(); ++k) {
    if (!leaves[k].admissible) continue;
    const int c = size_class(nodes, leaves[k]);
    if (c >= static_cast<int>(by_class.size())) by_class.resize(c + 1);
    by_class[c].push_back(k);
  }
  std::vector<FarClassSample> classes(by_class.size());
  for (std::size_t c = 0; c < by_class.size(); ++c) {
    const std::vector<std::size_t>& members = by_class[c];
    if (members.empty()) continue;
    const std::size_t stride = std::max<std::size_t>(1, members.size() / kSamplesPerClass);
    double stored = 0, span = 0, samples = 0, dense = 0;
    for (std::size_t s = stride / 2; s < members.size(); s += stride) {
      const BlockLeaf& l = leaves[members[s]];
      const HBlock b = build_block(kernel, nodes, nodes, l, eps, true);
      ++samples;
      if (!b.low_rank) {
        ++dense;
        continue;
      }
      stored += double(b.entries());
      span += 3.0 * double(nodes.clusters[l.row].size() + nodes.clusters[l.col].size());
    }
    classes[c].dense_share = dense / samples;
    classes[c].entries_per_span = span > 0 ? stored / span : 0;
  }
  return classes;
}

// Far blocks of a class where most samples were cheaper dense are built
// dense at once: ACA would reach the rank where low rank stops paying and
// be thrown away (on a block of stopes most leaf-sized far blocks, half
// the far field's time).
void build_dense_where_low_rank_does_not_pay(const ClusterTree& nodes,
                                             const std::vector<FarClassSample>& classes,
                                             std::vector<BlockLeaf>& leaves) {
  for (BlockLeaf& l : leaves)
    if (l.admissible && classes[size_class(nodes, l)].dense_share >= 0.5) l.admissible = false;
}

// Numbers H will store: the dense blocks exactly, each far block at its
// class's sampled rank (dense when that does not pay).
struct MatrixEntries {
  double diagonal = 0, rest = 0;  // the diagonal blocks (kept in double precision), the rest
};

MatrixEntries matrix_entries(const ClusterTree& nodes, const std::vector<BlockLeaf>& leaves,
                             const std::vector<FarClassSample>& classes) {
  MatrixEntries entries;
  for (const BlockLeaf& l : leaves) {
    const double m = 3.0 * double(nodes.clusters[l.row].size()),
                 n = 3.0 * double(nodes.clusters[l.col].size());
    if (!l.admissible) {
      (l.row == l.col ? entries.diagonal : entries.rest) += m * n;
      continue;
    }
    const FarClassSample& c = classes[size_class(nodes, l)];
    entries.rest +=
        std::min(m * n, (1 - c.dense_share) * c.entries_per_span * (m + n) + c.dense_share * m * n);
  }
  return entries;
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

CompressedPlan plan_compressed(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const QuadratureSettings& quadrature, const CompressedOptions& o) {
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
  const TractionKernel kernel(CollocationContext{mesh, elastic, quadrature}, plan.nodes);
  // The sample's ranks stand for their classes within a few per cent
  // (test_bem_compressed); 10% more keeps the estimate above what is stored.
  const double block_eps = 0.25 * o.tolerance;
  const std::vector<FarClassSample> classes =
      sample_far_classes(plan.nodes, plan.leaves, kernel, block_eps);
  build_dense_where_low_rank_does_not_pay(plan.nodes, classes, plan.leaves);
  const MatrixEntries entries = matrix_entries(plan.nodes, plan.leaves, classes);
  plan.single_precision = block_eps >= kSinglePrecisionTolerance;
  plan.matrix_entries = 1.1 * (entries.diagonal + entries.rest);
  plan.matrix_bytes =
      1.1 * (8.0 * entries.diagonal + (plan.single_precision ? 4.0 : 8.0) * entries.rest);
  const double n_dof = 3.0 * mesh.nodes.size();
  const double krylov_bytes = 8.0 * (o.restart + 3) * n_dof * kBasisCount;
  double jacobi_bytes = 0;
  for (int leaf : plan.nodes.leaves)
    jacobi_bytes += 8.0 * std::pow(3.0 * plan.nodes.clusters[leaf].size(), 2);
  plan.estimated_bytes = plan.matrix_bytes + krylov_bytes + jacobi_bytes;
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
                      HBlock& b = H.blocks()[k];
                      b = build_block(h_kernel, nodes, nodes, plan.leaves[k], block_eps, false);
                      // The diagonal blocks stay in double: their LU is the preconditioner.
                      if (plan.single_precision && b.row != b.col) b.store_single();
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
                      if (plan.single_precision) b.store_single();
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
    const BlockLeaf& leaf = plan.leaves[admissible[a]];
    stages.far_span += double(nodes.clusters[leaf.row].size() + nodes.clusters[leaf.col].size());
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
  figures.matrix_entries = double(hf.entries);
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
