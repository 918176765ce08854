// Stress and displacement at many points at once. Target points and
// elements are clustered (cluster_tree.h); a pair of clusters far apart
// (admissible: max(diam) <= eta dist, and every element beyond the
// one-point ratio, so the direct sums would use the one-point rule too)
// is summed by Chebyshev interpolation: the elements' point sources are
// spread onto p^3 nodes of their box (point_source.h), and/or the field is
// evaluated at p^3 nodes of the target box and interpolated to its points,
// whichever costs least; small far pairs are summed directly. Near pairs
// use the direct evaluator's element integrals, so near-wall points keep
// its quadrature and blend.
#pragma once

#include "field_evaluator.h"

#include <adit/progress.h>

#include <vector>

namespace adit::bem {

struct FastFieldSettings {
  double tolerance = 1e-5;  // relative, of the interpolated far pairs
  double eta = 1.0;
  std::size_t target_leaf_size = 32;
  std::size_t element_leaf_size = 32;
  int chebyshev_points = 0;  // per axis; 0: from the tolerance
  int threads = 1;
};

// Points per axis for `tolerance` at eta = 1 (measured against the
// direct sums, tests/plugins/bem_solver/fast_field_test.cpp).
int chebyshev_points_for(double tolerance);

// points in the mesh's local frame.
std::vector<PointEvaluation> evaluate_points_fast(
    const BoundaryMesh& mesh, const ElasticConstants& elastic, const CurrentBoundaryState& state,
    const EvaluationSettings& evaluation, const std::vector<Vec3>& points,
    const FastFieldSettings& settings, Progress& progress);

}  // namespace adit::bem
