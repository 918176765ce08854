// The right-hand sides of the collocation system without the load operator:
//   B_i,k = sum over elements e of int_e U(x_i, y) t_k(y) dS
// (the single layer of the twelve basis tractions, far_field_basis.h, at
// every node), 3N x 12 like BemSystem::rhs. Nodes and element centroids are
// clustered; a pair of clusters far apart (max(diam) <= eta dist, and every
// element beyond the one-point ratio of every node, so each of its entries
// is the one-point rule the dense assembly uses) is summed by Chebyshev
// interpolation: the elements' point loads spread onto p^3 nodes of their
// box and/or the displacement evaluated at p^3 nodes of the node box and
// interpolated, whichever costs least. Near pairs use the dense assembly's
// rule for every element (singular, near-singular, graded or one point).
// Each node sums its pairs in a fixed order: the same B for any thread count.
#pragma once

#include "boundary_mesh.h"
#include "element_quadrature.h"
#include "kelvin_kernels.h"

#include <adit/progress.h>

#include <Eigen/Core>

namespace adit::bem {

struct FastLoadSettings {
  double tolerance = 1e-5;  // relative, of the interpolated pairs
  double eta = 1.0;
  std::size_t leaf_size = 32;  // nodes, and elements, per leaf cluster
  int chebyshev_points = 0;    // per axis; 0: from the tolerance
  int threads = 1;
};

// Points per axis for `tolerance` (measured against the direct sums,
// tests/plugins/bem_solver/fast_loads_test.cpp).
int load_chebyshev_points_for(double tolerance);

Eigen::MatrixXd fast_loads(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                           const QuadratureSettings& quadrature, const FastLoadSettings& settings,
                           Progress& progress);

}  // namespace adit::bem
