// Stress on the walls, for every far-field basis case (perturbation part,
// tension positive): per element from its traction and the tangential
// gradient of the linear displacement, then averaged to nodes over the
// smooth patch around each node.
#pragma once

#include "boundary_mesh.h"
#include "far_field_basis.h"
#include "kelvin_kernels.h"

#include <array>
#include <vector>

namespace adit::bem {

using Sym = std::array<double, 6>;

// Displacements of every basis case: value(node, component, case).
struct BasisDisplacements {
  std::vector<double> values;  // (3 node + component) * kBasisCount + case
  double at(std::size_t node, int component, int k) const {
    return values[(3 * node + component) * kBasisCount + k];
  }
};

struct WallBasis {
  std::vector<std::array<Sym, kBasisCount>> element;  // at element centroids
  std::vector<std::array<Sym, kBasisCount>> node;     // smooth-patch averages
};

// Perturbation traction of basis case k at element node a (tension positive).
Vec3 basis_traction(const BoundaryMesh& mesh, const Element& e, int a, int k);

WallBasis recover_wall_stress(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                              const BasisDisplacements& u, double feature_angle_deg);

}  // namespace adit::bem
