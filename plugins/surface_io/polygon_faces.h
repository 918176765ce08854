// Shared by the text readers: a polygon of node indices becomes triangles.
#pragma once

#include <adit/geometry.h>

#include <cstdint>
#include <vector>

namespace adit::surface_io {

// Fans the polygon from its first node (exact for convex planar polygons,
// which is what mesh files hold). Triangles with a repeated node are
// skipped; returns how many were skipped.
inline std::size_t fan_triangulate(const std::vector<std::uint32_t>& polygon,
                                   std::vector<Triangle>& out) {
  std::size_t skipped = 0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    Triangle t{polygon[0], polygon[i], polygon[i + 1]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++skipped;
      continue;
    }
    out.push_back(t);
  }
  return skipped;
}

}  // namespace adit::surface_io
