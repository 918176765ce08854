// Trilinear sampling of per-point values on a Grid3D, with openings masked.
// Points inside an opening (mask 1) carry no value; where a cell mixes rock
// and opening corners, the opening corners get values extrapolated from the
// rock side (thesis section 4.4.2), so interpolated values and isosurfaces
// continue up to the wall instead of blending in garbage.
//
// Given a ScalarSource as the value, the extrapolation never leaves the
// quantity's physical range: the stress or displacement a value derives
// from is extrapolated linearly, component by component, and the value
// derived from that (principal stresses stay ordered, a shear or magnitude
// positive); a scalar with nothing to derive from (strength_factor) takes
// the mean of its nearest rock neighbours, so interpolation stays within
// the rock's values. Any other callable is extrapolated linearly as it is.
#pragma once

#include <adit/viz/scalar_source.h>

#include <adit/grid.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace adit::viz {

// Corner c of a cell: bit 0 = +x, bit 1 = +y, bit 2 = +z.
inline double trilinear(const double corner[8], double fx, double fy, double fz) {
  const double x00 = corner[0] + fx * (corner[1] - corner[0]);
  const double x10 = corner[2] + fx * (corner[3] - corner[2]);
  const double x01 = corner[4] + fx * (corner[5] - corner[4]);
  const double x11 = corner[6] + fx * (corner[7] - corner[6]);
  const double y0 = x00 + fy * (x10 - x00);
  const double y1 = x01 + fy * (x11 - x01);
  return y0 + fz * (y1 - y0);
}

class GridSampler {
 public:
  // Throws adit::Error naming the grid when dims, spacing or mask are invalid.
  explicit GridSampler(const Grid3D& grid);

  struct Cell {
    int i = 0, j = 0, k = 0;           // lower corner
    double fx = 0, fy = 0, fz = 0;     // local coordinates in [0, 1]
  };

  const Grid3D& grid() const { return grid_; }
  // The cell holding p; false when p lies outside the grid's box.
  bool locate(Vec3 p, Cell& cell) const;
  bool masked(std::size_t point) const { return has_mask_ && grid_.mask[point] != 0; }
  bool masked(int i, int j, int k) const { return masked(grid_.index(i, j, k)); }
  // Trilinear rock fraction at the cell position; below 0.5 is inside an opening.
  double rock_fraction(const Cell& cell) const;
  // Index of corner c of the cell (clamped on axes with a single layer).
  std::size_t corner_index(const Cell& cell, int c) const;
  // All eight at once: at[c] == corner_index(cell, c).
  void corner_indices(const Cell& cell, std::size_t (&at)[8]) const {
    const std::size_t base = grid_.index(cell.i, cell.j, cell.k);
    const std::size_t nx = static_cast<std::size_t>(grid_.dims[0]), nxy = nx * grid_.dims[1];
    const std::size_t dx = cell.i + 1 < grid_.dims[0] ? 1 : 0;
    const std::size_t dy = cell.j + 1 < grid_.dims[1] ? nx : 0;
    const std::size_t dz = cell.k + 1 < grid_.dims[2] ? nxy : 0;
    for (int c = 0; c < 8; ++c) at[c] = base + (c & 1 ? dx : 0) + (c & 2 ? dy : 0) + (c & 4 ? dz : 0);
  }

  // value(point index) for rock points; for an opening point, the mean of
  // linear extrapolations 2 v(p+d) - v(p+2d) over the nearest directions d
  // (axes, then face diagonals, then body diagonals) that reach rock; NaN if
  // no neighbour is rock. For a ScalarSource, as the file comment says.
  template <class Value>
  double value_or_extrapolated(int i, int j, int k, Value&& value) const;

  // Trilinear value at p, or NaN outside the grid or inside an opening.
  template <class Value>
  double sample(Vec3 p, Value&& value) const;

  // Same, at an already located cell.
  template <class Value>
  double sample(const Cell& cell, Value&& value) const;

  // Trilinear value with opening corners extrapolated, whatever the rock
  // fraction (for points on an opening's wall); NaN if a corner has no rock
  // neighbour.
  template <class Value>
  double interpolate(const Cell& cell, Value&& value) const;

 private:
  bool rock(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < grid_.dims[0] && j < grid_.dims[1] && k < grid_.dims[2] &&
           !masked(i, j, k);
  }
  const Grid3D& grid_;
  bool has_mask_ = false;
};

template <class Value>
double GridSampler::value_or_extrapolated(int i, int j, int k, Value&& value) const {
  if (!masked(i, j, k)) return value(grid_.index(i, j, k));
  if constexpr (std::is_same_v<std::decay_t<Value>, ScalarSource>) {
    const ScalarSource& source = value;
    if (const int n = source.basis_size(); n > 0) {
      double basis[6];
      for (int c = 0; c < n; ++c)
        basis[c] = value_or_extrapolated(i, j, k, [&](std::size_t item) { return source.basis(item, c); });
      return std::isnan(basis[0]) ? basis[0] : source.of_basis(basis);
    }
    // Nothing to derive from: the nearest rock values themselves.
    for (int distance2 = 1; distance2 <= 3; ++distance2) {
      double sum = 0;
      int count = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (dx * dx + dy * dy + dz * dz == distance2 && rock(i + dx, j + dy, k + dz)) {
              sum += source.at(grid_.index(i + dx, j + dy, k + dz));
              ++count;
            }
      if (count > 0) return sum / count;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
  for (int distance2 = 1; distance2 <= 3; ++distance2) {
    double sum = 0;
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx * dx + dy * dy + dz * dz != distance2) continue;
          if (!rock(i + dx, j + dy, k + dz)) continue;
          const double v1 = value(grid_.index(i + dx, j + dy, k + dz));
          if (rock(i + 2 * dx, j + 2 * dy, k + 2 * dz))
            sum += 2.0 * v1 - value(grid_.index(i + 2 * dx, j + 2 * dy, k + 2 * dz));
          else
            sum += v1;
          ++count;
        }
    if (count > 0) return sum / count;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

template <class Value>
double GridSampler::interpolate(const Cell& cell, Value&& value) const {
  double corner[8];
  std::size_t at[8];
  corner_indices(cell, at);
  bool any_masked = false;
  for (int c = 0; c < 8; ++c) any_masked |= masked(at[c]);
  for (int c = 0; c < 8; ++c) {
    if (!any_masked) {
      corner[c] = value(at[c]);
      continue;
    }
    const int i = std::min(cell.i + (c & 1), grid_.dims[0] - 1);
    const int j = std::min(cell.j + ((c >> 1) & 1), grid_.dims[1] - 1);
    const int k = std::min(cell.k + ((c >> 2) & 1), grid_.dims[2] - 1);
    corner[c] = value_or_extrapolated(i, j, k, value);
  }
  return trilinear(corner, cell.fx, cell.fy, cell.fz);
}

template <class Value>
double GridSampler::sample(const Cell& cell, Value&& value) const {
  if (has_mask_ && rock_fraction(cell) < 0.5) return std::numeric_limits<double>::quiet_NaN();
  return interpolate(cell, value);
}

template <class Value>
double GridSampler::sample(Vec3 p, Value&& value) const {
  Cell cell;
  if (!locate(p, cell)) return std::numeric_limits<double>::quiet_NaN();
  return sample(cell, value);
}

}  // namespace adit::viz
