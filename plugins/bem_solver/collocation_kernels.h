// The two operators of the collocation system as strip kernels, with
// exactly the quadrature of the dense assembly (assembly.cpp):
//   TractionKernel  H_ij = sum over elements e at node j of int_e N_j T(x_i, y) dS,
//                   node rows x node columns; the diagonal blocks are left
//                   zero (they come from the row sums, see compressed_system.h)
//   LoadKernel      the single layer of the twelve basis tractions, split by
//                   element owner (an element belongs to its first node):
//                   L_i,jk = sum over elements e owned by j of int_e U(x_i, y) t_k(y) dS,
//                   so the right-hand side B_ik = sum_j L_i,jk; node rows x
//                   node columns with 12 dofs each
// A dense leaf of H and its part of B come from the same integrals
// (TractionKernel::dense_block_with_loads).
#pragma once

#include "boundary_mesh.h"
#include "element_quadrature.h"
#include "kelvin_kernels.h"
#include "strip_kernel.h"

#include <vector>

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
  // The dense leaf (rows, cols) into h_out, and the loads of the elements
  // owned by cols added to loads (3 rows.size() x 12).
  void dense_block_with_loads(const Cluster& rows, const Cluster& cols, const Eigen::MatrixXd& densities,
                              Eigen::Ref<Eigen::MatrixXd> h_out, Eigen::Ref<Eigen::MatrixXd> loads) const;

 private:
  CollocationContext c_;
  const ClusterTree& nodes_;
};

// Per element (6 rows: traction for int U, and for int U (z - z_e)), the
// densities of the twelve basis cases (12 columns); see assembly.cpp.
Eigen::MatrixXd basis_densities(const BoundaryMesh& mesh);

class LoadKernel final : public StripKernel {
 public:
  LoadKernel(CollocationContext context, const ClusterTree& nodes, const Eigen::MatrixXd& densities);
  int row_dofs() const override { return 3; }
  int col_dofs() const override { return 12; }
  void row_strip(std::uint32_t row_position, const Cluster& cols, Eigen::Ref<Eigen::MatrixXd> out) const override;
  void col_strip(std::uint32_t col_position, const Cluster& rows, Eigen::Ref<Eigen::MatrixXd> out) const override;

 private:
  CollocationContext c_;
  const ClusterTree& nodes_;
  const Eigen::MatrixXd& densities_;
  std::vector<std::vector<std::uint32_t>> owned_;  // elements owned by each node
};

}  // namespace adit::bem
