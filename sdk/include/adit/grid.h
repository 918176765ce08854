// Structured 3D grids (sample points on a regular lattice) and point sets.
#pragma once

#include <adit/fields.h>
#include <adit/geometry.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace adit {

// Points are x-fastest: index = i + dims[0] * (j + dims[1] * k).
//   dims    number of sample points along x, y, z (cells + 1)
//   mask    #points, 1 where the point is inside an opening (no value)
struct Grid3D {
  std::string name;
  Vec3 origin;
  Vec3 spacing{1, 1, 1};
  std::array<int, 3> dims{0, 0, 0};
  FieldSet fields;
  std::vector<std::uint8_t> mask;

  std::size_t point_count() const {
    return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(dims[0]) * (j + static_cast<std::size_t>(dims[1]) * k);
  }
  Vec3 point(int i, int j, int k) const {
    return {origin.x + i * spacing.x, origin.y + j * spacing.y, origin.z + k * spacing.z};
  }
};

// Scattered points with named per-point attributes, e.g. seismic events
// (attributes "magnitude", "energy", "time") or tomography samples.
struct PointSet {
  std::string name;
  std::vector<Vec3> positions;
  FieldSet attributes;
};

}  // namespace adit
