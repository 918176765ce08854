// The two operators of the collocation system as strip kernels, with
// exactly the quadrature of the dense assembly (assembly.cpp):
//   TractionKernel      H_ij = sum over elements e at node j of int_e N_j T(x_i, y) dS,
//                       node rows x node columns; the diagonal blocks are left
//                       zero (they come from the row sums, see compressed_system.h)
//   DisplacementKernel  node rows x element columns, 6 dofs per element:
//                       int_e U(x_i, y) dS and int_e U(x_i, y) (z - z_e) dS,
//                       the single layer of constant and depth-linear tractions
#pragma once

#include "boundary_mesh.h"
#include "element_quadrature.h"
#include "kelvin_kernels.h"
#include "strip_kernel.h"

namespace adit::bem {

struct CollocationContext {
  const BoundaryMesh& mesh;
  const ElasticConstants& elastic;
  const QuadratureSettings& quadrature;
};

class TractionKernel final : public StripKernel {
 public:
  TractionKernel(CollocationContext context, const ClusterTree& nodes) : c_(context), nodes_(nodes) {}
  int row_dofs() const override { return 3; }
  int col_dofs() const override { return 3; }
  void row_strip(std::uint32_t row_position, const Cluster& cols, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void col_strip(std::uint32_t col_position, const Cluster& rows, Eigen::Ref<Eigen::MatrixXd> out) const override;

 private:
  CollocationContext c_;
  const ClusterTree& nodes_;
};

class DisplacementKernel final : public StripKernel {
 public:
  DisplacementKernel(CollocationContext context, const ClusterTree& nodes, const ClusterTree& elements)
      : c_(context), nodes_(nodes), elements_(elements) {}
  int row_dofs() const override { return 3; }
  int col_dofs() const override { return 6; }
  void row_strip(std::uint32_t row_position, const Cluster& cols, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void col_strip(std::uint32_t col_position, const Cluster& rows, Eigen::Ref<Eigen::MatrixXd> out) const override;

 private:
  CollocationContext c_;
  const ClusterTree& nodes_;
  const ClusterTree& elements_;
};

}  // namespace adit::bem
