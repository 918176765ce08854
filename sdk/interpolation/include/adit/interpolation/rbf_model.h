// A radial basis function interpolant with a linear polynomial term,
//   s(x) = sum_i w_i phi(|x - x_i|) + a0 + a1 x + a2 y + a3 z,
//   with sum_i w_i p(x_i) = 0 for p in {1, x, y, z},
// fitted exactly through its nodes by a dense solve (Eigen, LU with partial
// pivoting). Kernels: Hardy's multiquadric sqrt(r^2 + c^2) and the
// polyharmonic splines r and r^3 (the 3D thin-plate analogues). The linear
// term makes s reproduce constant and linear data exactly; when the nodes
// are coplanar (or collinear) the term is reduced to a constant. The solve
// works in coordinates centred on the nodes and scaled by their extent, so
// the result does not depend on where the data sits. A system whose
// estimated reciprocal condition number falls below 1e-14 is refused with
// an adit::Error that says what to change.
#pragma once

#include <adit/geometry.h>

#include <cmath>
#include <string>
#include <vector>

namespace adit::interpolation {

enum class RbfKernel { Multiquadric, Polyharmonic1, Polyharmonic3 };

class RbfModel {
 public:
  // shape: the multiquadric's c (same unit as the points; ignored by the
  // polyharmonic kernels). `what` names the system in messages
  // ("adit.interpolator.hardy_multiquadric: the global system").
  static RbfModel fit(RbfKernel kernel, double shape, const std::vector<Vec3>& nodes,
                      const std::vector<double>& values, const std::string& what);

  double value(const Vec3& point) const {
    const Vec3 q = scale_ * (point - centre_);
    double sum = poly_[0];
    if (linear_) sum += poly_[1] * q.x + poly_[2] * q.y + poly_[3] * q.z;
    // One loop per kernel: the hot path of every evaluation.
    switch (kernel_) {
      case RbfKernel::Multiquadric: return sum + weighted_sum(q, [c2 = c2_](double r2) { return std::sqrt(r2 + c2); });
      case RbfKernel::Polyharmonic1: return sum + weighted_sum(q, [](double r2) { return std::sqrt(r2); });
      case RbfKernel::Polyharmonic3: return sum + weighted_sum(q, [](double r2) { return r2 * std::sqrt(r2); });
    }
    return sum;
  }

  std::size_t size() const { return nodes_.size(); }
  double reciprocal_condition() const { return rcond_; }

 private:
  template <class Kernel>
  double weighted_sum(const Vec3& q, Kernel kernel) const {
    double sum = 0;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Vec3 d = q - nodes_[i];
      sum += weights_[i] * kernel(dot(d, d));
    }
    return sum;
  }
  double phi(double r2) const {
    switch (kernel_) {
      case RbfKernel::Multiquadric: return std::sqrt(r2 + c2_);
      case RbfKernel::Polyharmonic1: return std::sqrt(r2);
      case RbfKernel::Polyharmonic3: return r2 * std::sqrt(r2);
    }
    return 0.0;
  }

  RbfKernel kernel_ = RbfKernel::Multiquadric;
  double c2_ = 0;        // squared shape parameter in scaled units
  Vec3 centre_;
  double scale_ = 1;     // 1 / extent
  bool linear_ = true;
  std::vector<Vec3> nodes_;  // scaled
  std::vector<double> weights_;
  double poly_[4] = {0, 0, 0, 0};
  double rcond_ = 1;
};

}  // namespace adit::interpolation
