// Nearest-neighbour queries on a fixed set of 3D points: a k-d tree
// (nanoflann) built once, queried many times from const methods (safe from
// several threads at once). Distances are Euclidean, returned squared.
#pragma once

#include <adit/geometry.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace adit::interpolation {

struct Neighbour {
  std::size_t index;          // into the points given to the constructor
  double squared_distance;
};

class NeighbourSearch {
 public:
  // Copies the points; an empty set is allowed (queries then find nothing).
  explicit NeighbourSearch(std::vector<Vec3> points);
  ~NeighbourSearch();
  NeighbourSearch(const NeighbourSearch&) = delete;
  NeighbourSearch& operator=(const NeighbourSearch&) = delete;

  std::size_t size() const { return points_.size(); }
  const std::vector<Vec3>& points() const { return points_; }

  // The k nearest points (fewer when the set is smaller), nearest first;
  // equal distances keep a fixed order, so results are deterministic.
  std::vector<Neighbour> nearest(const Vec3& query, std::size_t k) const;
  // The index of the nearest point; the set must not be empty.
  std::size_t nearest_index(const Vec3& query) const;
  // Every point strictly closer than radius, nearest first.
  std::vector<Neighbour> within(const Vec3& query, double radius) const;

 private:
  struct Tree;
  std::vector<Vec3> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace adit::interpolation
