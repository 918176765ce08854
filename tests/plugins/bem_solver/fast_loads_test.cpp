// The right-hand sides by fast_loads() against the dense assembly's
// (assembly.cpp, every element integrated at every node): exact without
// far pairs, within the tolerance with them, the same for any thread count.
#include "fast_loads.h"
#include "bem_system.h"
#include "boundary_mesh.h"
#include "test_meshes.h"

#include <adit/progress.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cstdio>

namespace adit::bem::test {
namespace {

// A sphere beside a tunnel stub at a mine's depth: far pairs between and
// within the openings, elements of two sizes.
BoundaryMesh two_openings() {
  return build_boundary_mesh(
      {geodesic_sphere(5.0, 12, {0, 0, -800.0}), cylinder(3.0, -10.0, 10.0, 24)});
}

// max over columns of max_i |A_ik - B_ik| / max_i |B_ik|.
double column_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  double worst = 0;
  for (Eigen::Index k = 0; k < B.cols(); ++k)
    worst = std::max(worst,
                     (A.col(k) - B.col(k)).cwiseAbs().maxCoeff() / B.col(k).cwiseAbs().maxCoeff());
  return worst;
}

struct Reference {
  BoundaryMesh mesh = two_openings();
  ElasticConstants elastic{30000.0, 0.2};
  QuadratureSettings quadrature = make_quadrature_settings(6, 2.0, 4.0, 10.0);
  Eigen::MatrixXd dense;
  Reference() {
    SilentProgress progress;
    dense = assemble_system(mesh, elastic, quadrature, 2, progress).rhs;
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

TEST_CASE("fast loads without far pairs are the dense right-hand side") {
  const Reference& r = reference();
  FastLoadSettings s;
  s.eta = 0;  // nothing admissible: every pair by the assembly's rule
  s.threads = 2;
  SilentProgress progress;
  const Eigen::MatrixXd B = fast_loads(r.mesh, r.elastic, r.quadrature, s, progress);
  REQUIRE(B.rows() == r.dense.rows());
  REQUIRE(B.cols() == r.dense.cols());
  CHECK(column_error(B, r.dense) < 1e-12);
}

TEST_CASE("fast loads agree with the dense right-hand side within the tolerance") {
  const Reference& r = reference();
  SilentProgress progress;
  for (double tolerance : {1e-4, 1e-5, 2.5e-6, 1e-7}) {
    FastLoadSettings s;
    s.tolerance = tolerance;
    s.threads = 2;
    const double error =
        column_error(fast_loads(r.mesh, r.elastic, r.quadrature, s, progress), r.dense);
    std::printf("tolerance %.1e: %d Chebyshev points, largest column error %.2e\n", tolerance,
                load_chebyshev_points_for(tolerance), error);
    CHECK(error <= tolerance);
  }
  // Each further point per axis gains accuracy (the calibration of
  // load_chebyshev_points_for).
  double previous = 1;
  for (int p = 2; p <= 6; ++p) {
    FastLoadSettings s;
    s.chebyshev_points = p;
    s.threads = 2;
    const double error =
        column_error(fast_loads(r.mesh, r.elastic, r.quadrature, s, progress), r.dense);
    std::printf("%d Chebyshev points: largest column error %.2e\n", p, error);
    CHECK(error < previous);
    previous = error;
  }
}

TEST_CASE("fast loads are the same for one or two threads") {
  const Reference& r = reference();
  SilentProgress progress;
  FastLoadSettings one, two;
  two.threads = 2;
  const Eigen::MatrixXd a = fast_loads(r.mesh, r.elastic, r.quadrature, one, progress);
  const Eigen::MatrixXd b = fast_loads(r.mesh, r.elastic, r.quadrature, two, progress);
  CHECK(a == b);
}

}  // namespace
}  // namespace adit::bem::test
