// A localized multiquadric: a partition of unity over patches. Each patch is
// centred on a data point and holds its k nearest points; its support
// radius R is the distance to the k-th of them, so every data point strictly
// inside a patch is one of its nodes. Patches are added (in data order)
// until every point lies within R/2 of a patch centre, where the blending
// weight is at least 0.19. The interpolant is
//   s(x) = sum_p w_p(x) s_p(x) / sum_p w_p(x),
//   w_p(x) = (1 - d)^4 (4 d + 1), d = |x - centre_p| / R_p  (Wendland C2),
// which is exact at the data points (every patch weighing a point has it as
// a node) and reproduces linear fields (each patch does). Where no patch
// reaches, the nearest patch's multiquadric is used.
#pragma once

#include <adit/interpolation/neighbour_search.h>
#include <adit/interpolation/rbf_model.h>
#include <adit/interpolation/scattered_data.h>

#include <adit/interpolator.h>

#include <memory>
#include <vector>

namespace adit::hardy_multiquadric {

struct Patch {
  double radius;
  interpolation::RbfModel model;  // in the data's local frame
};

class PartitionOfUnityInterpolant : public Interpolant {
 public:
  // neighbours: points per patch; shape: the multiquadric's c.
  PartitionOfUnityInterpolant(const interpolation::ScatteredData& data, std::size_t neighbours, double shape,
                              const std::string& component, Progress& progress);
  double value(const Vec3& point) const override;
  std::size_t patch_count() const { return patches_.size(); }

 private:
  Vec3 frame_centre_;
  std::vector<Patch> patches_;
  std::unique_ptr<interpolation::NeighbourSearch> centres_;
  double max_radius_ = 0;
};

}  // namespace adit::hardy_multiquadric
