// Tensor-product Chebyshev interpolation on a box: p nodes per axis (the
// roots of T_p), p^3 in all. A field smooth over the box (its sources at
// least a box diameter away) is interpolated from its values at the nodes:
//   f(x) ~ sum_m w_m(x) f(x_m),  w_m(x) = l_i(x) l_j(y) l_k(z),
// m = (i p + j) p + k. The same weights spread point sources onto the
// nodes (anterpolation), which is the transpose.
#pragma once

#include "cluster_tree.h"

#include <vector>

namespace adit::bem {

class ChebyshevBox {
 public:
  // A flat side (all points in one plane) is widened to a small fraction
  // of the longest, so the map to [-1, 1] stays finite.
  ChebyshevBox(const Box& box, int points_per_axis);

  int points_per_axis() const { return p_; }
  int node_count() const { return p_ * p_ * p_; }
  Vec3 node(int m) const;
  // weights: node_count() values w_m(x).
  void weights(Vec3 x, double* weights) const;

 private:
  Vec3 centre_, half_;
  int p_;
};

}  // namespace adit::bem
