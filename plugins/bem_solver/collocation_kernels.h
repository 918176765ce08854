// The traction operator of the collocation system as a strip kernel, with
// exactly the quadrature of the dense assembly (assembly.cpp):
//   TractionKernel  H_ij = sum over elements e at node j of int_e N_j T(x_i, y) dS,
//                   node rows x node columns; the diagonal blocks are left
//                   zero (they come from the row sums, see compressed_system.h)
// and the single-layer integrals of one element seen from one node that
// the loads need (fast_loads.h), by the same rules.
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
  TractionKernel(CollocationContext context, const ClusterTree& nodes)
      : c_(context), nodes_(nodes) {}
  int row_dofs() const override { return 3; }
  int col_dofs() const override { return 3; }
  void row_strip(std::uint32_t row_position, const Cluster& cols,
                 Eigen::Ref<Eigen::MatrixXd> out) const override;
  void col_strip(std::uint32_t col_position, const Cluster& rows,
                 Eigen::Ref<Eigen::MatrixXd> out) const override;

 private:
  CollocationContext c_;
  const ClusterTree& nodes_;
};

// g = int_e U(x_i, y) dS and g_z = int_e U(x_i, y) z(y) dS, by the rule
// the dense assembly takes for node i and element e.
void single_layer_from_node(const CollocationContext& c, std::uint32_t i, const Element& e, Mat3& g,
                            Mat3& g_z);

// The same for node i and each of `count` elements (g[k], g_z[k] for
// elements[k]), the fixed rules' kernels evaluated in batches: the same
// values to the last bit.
void single_layers_from_node(const CollocationContext& c, std::uint32_t i,
                             const std::uint32_t* elements, std::size_t count, std::vector<Mat3>& g,
                             std::vector<Mat3>& g_z);

}  // namespace adit::bem
