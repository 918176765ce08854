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
#include <limits>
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

enum class FieldMethod { Automatic, Direct, Fast };

struct EvaluationSettings {
  QuadratureSettings quadrature;
  double blend_fraction = 0.5;  // of the nearest element's size
  FieldMethod method = FieldMethod::Automatic;  // fast_field.h for many points
  double tolerance = 1e-5;                      // of the fast evaluation's far blocks
};

// x in the mesh's local frame (model coordinates minus mesh.origin).
PointEvaluation evaluate_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                               const CurrentBoundaryState& state, const EvaluationSettings& settings, Vec3 x);

// The pieces of evaluate_point(), for evaluators that sum the elements
// their own way (fast_field.h): the identity's sums at one point, what one
// element adds to them with the distance-graded quadrature, and the
// inside test and near-wall blend that turn them into the result.
struct RawEvaluation {
  std::array<double, 6> stress{};
  Vec3 displacement;
  double winding = 0;  // generalized winding number
  double nearest_distance = std::numeric_limits<double>::infinity();
  std::size_t nearest_element = 0;
  std::array<double, 3> nearest_bary{};
};

void add_element(const BoundaryMesh& mesh, const ElasticConstants& elastic, const CurrentBoundaryState& state,
                 const QuadratureSettings& quadrature, Vec3 x, std::size_t element, RawEvaluation& out);

// The one-point rule of add_element() for elements beyond the far ratio.
void add_far(const ElasticConstants& elastic, const FarElement& element, Vec3 x, RawEvaluation& out);

// raw must hold every element's contribution at its point x; its nearest
// element must be right whenever it lies within the blend distance.
PointEvaluation finish_point(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                             const CurrentBoundaryState& state, const EvaluationSettings& settings,
                             const RawEvaluation& raw);

}  // namespace adit::bem
