// The entries of one operator between two cluster trees, delivered as
// strips: all rows of one row entity against a column cluster, or all
// columns of one column entity against a row cluster. Entities carry a
// few degrees of freedom each (a node: 3 displacement components).
#pragma once

#include "cluster_tree.h"

#include <Eigen/Core>

namespace adit::bem {

class StripKernel {
 public:
  virtual ~StripKernel() = default;
  virtual int row_dofs() const = 0;
  virtual int col_dofs() const = 0;
  // out: row_dofs x (cols.size() * col_dofs); column q * col_dofs + c is
  // dof c of the entity at tree position cols.begin + q. Overwrites out.
  virtual void row_strip(std::uint32_t row_position, const Cluster& cols, Eigen::Ref<Eigen::MatrixXd> out) const = 0;
  // out: (rows.size() * row_dofs) x col_dofs, laid out likewise.
  virtual void col_strip(std::uint32_t col_position, const Cluster& rows, Eigen::Ref<Eigen::MatrixXd> out) const = 0;
};

}  // namespace adit::bem
