// Shepard's inverse-distance weighting over the `neighbours` nearest data
// points (0: all of them):
//   s(x) = sum_i d_i^-p f_i / sum_i d_i^-p,  s(x_i) = f_i.
// Exact at the data points and reproduces constants; it does not reproduce
// linear fields (flat spots at every data point). With a finite neighbour
// count s jumps slightly where the set of nearest points changes.
#pragma once

#include <adit/interpolator.h>

namespace adit::shepard {

class InverseDistance : public Interpolator {
 public:
  std::string id() const override { return "adit.interpolator.inverse_distance"; }
  std::string name() const override { return "Shepard inverse-distance weighting"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  bool exact() const override { return true; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::shepard
