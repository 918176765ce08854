// Merges exactly coincident points into shared nodes (STL stores every
// triangle's corners separately). Exact: no tolerance, so welding never
// changes geometry; -0.0 and +0.0 are the same point.
#pragma once

#include <adit/geometry.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace adit::viz {

class VertexWelder {
 public:
  // Index of `point` in vertices(), adding it at first sight (so the order
  // is the order of first appearance: deterministic).
  std::uint32_t add(Vec3 point);
  const std::vector<Vec3>& vertices() const { return vertices_; }
  std::vector<Vec3> take_vertices() { return std::move(vertices_); }

 private:
  struct Key {
    std::uint64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> index_;
  std::vector<Vec3> vertices_;
};

}  // namespace adit::viz
