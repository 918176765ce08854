#include <adit/interpolation/neighbour_search.h>

#include <nanoflann.hpp>

#include <algorithm>

namespace adit::interpolation {

namespace {
// nanoflann reads coordinates through this adaptor.
struct PointCloud {
  const std::vector<Vec3>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    const Vec3& p = (*points)[i];
    return dim == 0 ? p.x : dim == 1 ? p.y : p.z;
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3,
                                                   std::size_t>;

// Nearest first; ties by index, so the order never depends on the tree.
void sort_neighbours(std::vector<Neighbour>& found) {
  std::sort(found.begin(), found.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.squared_distance != b.squared_distance ? a.squared_distance < b.squared_distance : a.index < b.index;
  });
}
}  // namespace

struct NeighbourSearch::Tree {
  PointCloud cloud;
  KdTree index;
  explicit Tree(const std::vector<Vec3>* points)
      : cloud{points}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}  // builds the tree
};

NeighbourSearch::NeighbourSearch(std::vector<Vec3> points) : points_(std::move(points)) {
  if (!points_.empty()) tree_ = std::make_unique<Tree>(&points_);
}

NeighbourSearch::~NeighbourSearch() = default;

std::vector<Neighbour> NeighbourSearch::nearest(const Vec3& query, std::size_t k) const {
  k = std::min(k, points_.size());
  if (k == 0) return {};
  std::vector<std::size_t> indices(k);
  std::vector<double> distances(k);
  const double q[3] = {query.x, query.y, query.z};
  const std::size_t found = tree_->index.knnSearch(q, k, indices.data(), distances.data());
  std::vector<Neighbour> out(found);
  for (std::size_t i = 0; i < found; ++i) out[i] = {indices[i], distances[i]};
  sort_neighbours(out);
  return out;
}

std::size_t NeighbourSearch::nearest_index(const Vec3& query) const { return nearest(query, 1).at(0).index; }

std::vector<Neighbour> NeighbourSearch::within(const Vec3& query, double radius) const {
  if (points_.empty() || !(radius > 0)) return {};
  std::vector<std::pair<std::size_t, double>> matches;
  const double q[3] = {query.x, query.y, query.z};
  tree_->index.radiusSearch(q, radius * radius, matches, nanoflann::SearchParams(32, 0.0f, false));
  std::vector<Neighbour> out;
  out.reserve(matches.size());
  for (const auto& [index, d2] : matches)
    if (d2 < radius * radius) out.push_back({index, d2});
  sort_neighbours(out);
  return out;
}

}  // namespace adit::interpolation
