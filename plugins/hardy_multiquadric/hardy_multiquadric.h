// Hardy's multiquadric, phi(r) = sqrt(r^2 + c^2), with a linear polynomial
// term (rbf_model.h): exact at the data points, and reproduces constant and
// linear fields exactly. Two ways to fit:
//   global - one dense system over all points (O(n^2) memory, O(n^3) time);
//   local  - a partition of unity (partition_of_unity.h): overlapping
//            patches of the `neighbours` nearest points, each an exact
//            multiquadric, blended with Wendland weights; still exact at the
//            data points, O(n) memory, for large sets;
//   auto   - global up to 1,500 points, local above.
// c defaults to the data's mean nearest-neighbour distance.
#pragma once

#include <adit/interpolator.h>

namespace adit::hardy_multiquadric {

inline constexpr std::size_t kGlobalLimitForAuto = 1500;
inline constexpr std::size_t kGlobalLimit = 10000;  // 800 MB and minutes of LU beyond

class HardyMultiquadric : public Interpolator {
 public:
  std::string id() const override { return "adit.interpolator.hardy_multiquadric"; }
  std::string name() const override { return "Hardy multiquadric"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  bool exact() const override { return true; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::hardy_multiquadric
