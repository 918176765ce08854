#include "partition_of_unity.h"

#include <algorithm>
#include <cmath>

namespace adit::hardy_multiquadric {

namespace {
double wendland(double d) {
  if (d >= 1.0) return 0.0;
  const double t = 1.0 - d;
  return t * t * t * t * (4.0 * d + 1.0);
}
}  // namespace

PartitionOfUnityInterpolant::PartitionOfUnityInterpolant(const interpolation::ScatteredData& data,
                                                         std::size_t neighbours, double shape,
                                                         const std::string& component, Progress& progress)
    : frame_centre_(data.centre) {
  const std::vector<Vec3>& points = data.points();
  const std::size_t n = points.size();
  const std::size_t k = std::min(neighbours, n);
  std::vector<char> covered(n, 0);
  std::vector<Vec3> centres;
  std::vector<Vec3> nodes(k);
  std::vector<double> values(k);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 256 == 0) {
      progress.check();
      progress.report(static_cast<double>(i) / n, "fitting multiquadric patches");
    }
    if (covered[i]) continue;
    const std::vector<interpolation::Neighbour> found = data.search->nearest(points[i], k);
    const double radius = std::sqrt(found.back().squared_distance);
    for (std::size_t j = 0; j < found.size(); ++j) {
      nodes[j] = points[found[j].index];
      values[j] = data.values[found[j].index];
      if (found[j].squared_distance < 0.25 * radius * radius) covered[found[j].index] = 1;
    }
    covered[i] = 1;
    patches_.push_back({radius, interpolation::RbfModel::fit(interpolation::RbfKernel::Multiquadric, shape, nodes,
                                                             values, component + ": the patch around point " +
                                                                         std::to_string(i))});
    centres.push_back(points[i]);
    max_radius_ = std::max(max_radius_, radius);
  }
  centres_ = std::make_unique<interpolation::NeighbourSearch>(std::move(centres));
  progress.report(1.0, "fitting multiquadric patches");
}

double PartitionOfUnityInterpolant::value(const Vec3& point) const {
  const Vec3 q = point - frame_centre_;
  double sum = 0, weight_sum = 0;
  for (const interpolation::Neighbour& n : centres_->within(q, max_radius_)) {
    const Patch& patch = patches_[n.index];
    const double w = wendland(std::sqrt(n.squared_distance) / patch.radius);
    if (w <= 0) continue;
    sum += w * patch.model.value(q);
    weight_sum += w;
  }
  if (weight_sum > 0) return sum / weight_sum;
  return patches_[centres_->nearest_index(q)].model.value(q);
}

}  // namespace adit::hardy_multiquadric
