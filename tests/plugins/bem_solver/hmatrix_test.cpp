// The hierarchical matrix of the collocation system on its own: rounding
// its blocks to single precision halves the memory and leaves every
// product within a few times 2^-24 of the double one.
#include "hmatrix.h"
#include "collocation_kernels.h"
#include "compressed_system.h"
#include "test_meshes.h"

#include <adit/progress.h>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cstdio>

namespace adit::bem::test {
namespace {

TEST_CASE("blocks rounded to single precision: half the memory, products as in double") {
  // A sphere and a box stope beside it: low-rank blocks, and dense ones
  // near and far.
  const BoundaryMesh mesh = build_boundary_mesh(sphere_beside_stope(12));
  const ElasticConstants elastic(30000.0, 0.2);
  const QuadratureSettings quadrature = make_quadrature_settings(6, 2.0, 4.0, 10.0);
  CompressedOptions options;
  const CompressedPlan plan = plan_compressed(mesh, elastic, quadrature, options);
  CHECK(plan.single_precision);  // the default tolerance, 1e-5, allows it
  options.tolerance = 1e-7;
  CHECK_FALSE(plan_compressed(mesh, elastic, quadrature, options).single_precision);

  const TractionKernel kernel(CollocationContext{mesh, elastic, quadrature}, plan.nodes);
  SilentProgress progress;
  const HMatrix doubles =
      build_hmatrix(kernel, plan.nodes, plan.nodes, plan.leaves, 2.5e-6, 2, progress, "test");
  HMatrix singles = doubles;
  std::size_t rounded = 0, low_rank_rounded = 0;
  for (HBlock& b : singles.blocks()) {
    if (b.row == b.col) continue;
    b.store_single();
    rounded += b.is_single();
    low_rank_rounded += b.is_single() && b.low_rank;
  }
  REQUIRE(low_rank_rounded > 0);
  REQUIRE(rounded > low_rank_rounded);  // dense blocks too
  const HMatrixFigures fd = doubles.figures(), fs = singles.figures();
  CHECK(fs.entries == fd.entries);
  CHECK(fs.mean_rank == fd.mean_rank);
  CHECK(double(fs.bytes) < 0.6 * double(fd.bytes));

  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(3 * Eigen::Index(mesh.nodes.size()), 12);
  const Eigen::MatrixXd yd = doubles.apply(X, 2), ys = singles.apply(X, 2);
  const double difference = (yd - ys).norm() / yd.norm();
  std::printf("%zu nodes: %zu of %zu blocks rounded, %.1f -> %.1f MB, products differ by %.2e\n",
              mesh.nodes.size(), rounded, singles.blocks().size(), fd.bytes / 1e6, fs.bytes / 1e6,
              difference);
  // Rounding alone is 6e-8 of each number; the products sum in double.
  CHECK(difference > 0);
  CHECK(difference < 1e-7);
  // The same to the last bit on one thread or two.
  CHECK(singles.apply(X, 1) == ys);
  CHECK(doubles.apply(X, 1) == yd);
}

}  // namespace
}  // namespace adit::bem::test
