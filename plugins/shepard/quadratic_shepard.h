// Franke and Nielson's modified quadratic Shepard method (in 3D as Renka's
// QSHEP3D):
//   s(x) = sum_k W_k(x) Q_k(x) / sum_k W_k(x),
//   W_k(x) = ((R_w,k - d_k)_+ / (R_w,k d_k))^2,
// where R_w,k reaches the `weight_neighbours` nearest other points of node
// k, so each point weighs only near itself, and Q_k is the quadratic
// through (x_k, f_k) fitted by weighted least squares, weights
// ((R_q - d)_+ / (R_q d))^2, to the `quadratic_neighbours` nearest other
// points. Exact at the data points; reproduces constant, linear and
// quadratic fields (each Q_k does) unless a node's neighbours are too few
// or coplanar for a quadratic, where the least-squares fit takes the
// minimum-norm solution. Where no weight reaches, the nearest node's Q_k.
#pragma once

#include <adit/interpolator.h>

namespace adit::shepard {

class QuadraticShepard : public Interpolator {
 public:
  std::string id() const override { return "adit.interpolator.quadratic_shepard"; }
  std::string name() const override { return "Modified quadratic Shepard (Franke-Nielson)"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  bool exact() const override { return true; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::shepard
