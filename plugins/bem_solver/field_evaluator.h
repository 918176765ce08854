// Stress and displacement at points in the rock by Somigliana's identities,
// for the current far field. Points closer to the wall than a fraction of
// the local element size are blended linearly between the recovered wall
// value and the identity evaluated at that distance, where the discrete
// surface no longer pollutes the kernels. Points inside an opening
// (generalized winding number > 1/2) are flagged.
#pragma once

#include "boundary_mesh.h"
#include "element_quadrature.h"
#include "kelvin_kernels.h"

#include <array>
#include <vector>

namespace adit::bem {

// One-point summary of an element for the far field: all an element
// contributes when it is many element sizes away.
struct FarElement {
  Vec3 centroid, normal;
  Vec3 area_traction, area_displacement;  // area times the centroid values
  double area = 0, size_squared = 0;
};

struct CurrentBoundaryState {
  std::vector<Vec3> displacement;                   // per node (perturbation)
  std::vector<std::array<Vec3, 3>> traction;        // per element node (perturbation)
  std::vector<std::array<double, 6>> wall_stress;   // per node (perturbation, tension positive)
  std::vector<FarElement> far;                      // from prepare_far_field()
};

// Fills state.far from the displacements and tractions; call after changing them.
void prepare_far_field(const BoundaryMesh& mesh, CurrentBoundaryState& state);

struct PointEvaluation {
  std::array<double, 6> stress{};  // perturbation, tension positive
  Vec3 displacement;
  bool inside = false;
};

struct EvaluationSettings {
  QuadratureSettings quadrature;
  double blend_fraction = 0.5;  // of the nearest element's size
};

// x in the mesh's local frame (model coordinates minus mesh.origin).
PointEvaluation evaluate_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const CurrentBoundaryState& state, const EvaluationSettings& settings, Vec3 x);

}  // namespace adit::bem
