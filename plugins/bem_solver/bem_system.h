// The collocation system H u = B for the twelve unit far fields.
//   H    3N x 3N, row-major (node-major: dof 3 i + component)
//   rhs  3N x 12, one column per far-field basis case (far_field_basis.h)
#pragma once

#include "boundary_mesh.h"
#include "element_quadrature.h"
#include "kelvin_kernels.h"

#include <adit/progress.h>

#include <Eigen/Core>

namespace adit::bem {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BemSystem {
  RowMatrix H;
  Eigen::MatrixXd rhs;
};

BemSystem assemble_system(const BoundaryMesh& mesh, const ElasticConstants& elastic,
                          const QuadratureSettings& quadrature, int threads, Progress& progress);

}  // namespace adit::bem
