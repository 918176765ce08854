// Stress and displacement at many points at once. Target points are
// clustered like the elements; where a cluster of elements is far from a
// cluster of points (admissible, and at least seven_point_ratio element
// sizes away) its field over those points is a low-rank (ACA+) product with
// one fixed quadrature rule; near pairs use the direct evaluator's
// element integrals, so near-wall points keep its quadrature and blend.
#pragma once

#include "field_evaluator.h"

#include <adit/progress.h>

#include <vector>

namespace adit::bem {

struct FastFieldSettings {
  double tolerance = 1e-5;  // relative, per far block
  double eta = 1.0;
  std::size_t target_leaf_size = 64;
  int threads = 1;
};

// points in the mesh's local frame.
std::vector<PointEvaluation> evaluate_points_fast(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                                                  const CurrentBoundaryState& state,
                                                  const EvaluationSettings& evaluation,
                                                  const std::vector<Vec3>& points, const FastFieldSettings& settings,
                                                  Progress& progress);

}  // namespace adit::bem
