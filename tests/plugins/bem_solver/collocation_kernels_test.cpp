// The strips of H that the compressed solver reads against the dense
// assembly's matrix: every rule (Duffy, subdivision, 7, 3 and 1 point) is
// chosen per pair as the dense assembly chooses it, so the entries agree to
// rounding, whether a strip is a row or a column and whatever the cluster;
// the loads' batched single-layer integrals equal the pair-by-pair ones.
#include "collocation_kernels.h"
#include "bem_system.h"
#include "compressed_system.h"
#include "test_meshes.h"

#include <adit/progress.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace adit::bem::test {
namespace {

// Pairs from coincident to 30 element sizes apart.
struct SphereBesideStope {
  const BoundaryMesh mesh = build_boundary_mesh(sphere_beside_stope(6));
  const ElasticConstants elastic{30000.0, 0.2};
  const QuadratureSettings quadrature = make_quadrature_settings(6, 2.0, 4.0, 10.0);
};

TEST_CASE_METHOD(SphereBesideStope,
                 "row and column strips of H equal the dense assembly's entries") {
  SilentProgress progress;
  const BemSystem dense = assemble_system(mesh, elastic, quadrature, 1, progress);
  const CompressedPlan plan = plan_compressed(mesh, elastic, quadrature, CompressedOptions{});
  const ClusterTree& tree = plan.nodes;
  const TractionKernel kernel(CollocationContext{mesh, elastic, quadrature}, tree);
  const double scale = dense.H.cwiseAbs().maxCoeff();
  // Sums over the up to six elements at a node are taken in another order
  // than the dense assembly's: a few roundings of the largest entry. A
  // wrong rule for one pair would be off by 1e-6 of it or more.
  const double tolerance = 1e-14 * scale;
  double worst = 0;
  auto entry = [&](std::uint32_t row_position, std::uint32_t col_position, int r, int c) {
    const std::uint32_t i = tree.order[row_position], j = tree.order[col_position];
    return i == j ? 0.0 : dense.H(3 * i + r, 3 * j + c);  // diagonal blocks come from row sums
  };
  for (const Cluster* cluster : {&tree.clusters[0], &tree.clusters[tree.leaves[3]]}) {
    const Eigen::Index n = 3 * Eigen::Index(cluster->size());
    for (std::uint32_t p = 0; p < tree.order.size(); p += 7) {
      Eigen::MatrixXd row(3, n), col(n, 3);
      kernel.row_strip(p, *cluster, row);
      kernel.col_strip(p, *cluster, col);
      for (std::uint32_t q = cluster->begin; q < cluster->end; ++q)
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            const Eigen::Index k = 3 * Eigen::Index(q - cluster->begin);
            worst = std::max(worst, std::fabs(row(r, k + c) - entry(p, q, r, c)));
            worst = std::max(worst, std::fabs(col(k + r, c) - entry(q, p, r, c)));
          }
    }
  }
  INFO("largest difference " << worst / scale << " of the largest entry");
  CHECK(worst <= tolerance);
  CHECK(mesh.nodes.size() > 400);
}

TEST_CASE_METHOD(SphereBesideStope,
                 "batched single-layer integrals equal single_layer_from_node to the last bit") {
  const CollocationContext context{mesh, elastic, quadrature};
  // Every element, so every rule and more than one chunk of kernel points.
  std::vector<std::uint32_t> elements(mesh.elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) elements[e] = static_cast<std::uint32_t>(e);
  std::vector<Mat3> g, g_z;
  for (std::uint32_t i = 0; i < mesh.nodes.size(); i += 37) {
    single_layers_from_node(context, i, elements.data(), elements.size(), g, g_z);
    REQUIRE(g.size() == elements.size());
    for (std::size_t k = 0; k < elements.size(); ++k) {
      Mat3 one, one_z;
      single_layer_from_node(context, i, mesh.elements[k], one, one_z);
      REQUIRE(g[k] == one);
      REQUIRE(g_z[k] == one_z);
    }
  }
}

}  // namespace
}  // namespace adit::bem::test
