// The enclosed volume of a triangle surface by the divergence theorem, for
// tests: positive for a closed surface whose triangles face outwards.
// Taken about a point on or inside the surface (its first vertex by
// default) so that mine coordinates of a million metres do not cancel.
#pragma once

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace adit::test {

inline double signed_volume(const std::vector<Vec3>& points,
                            const std::vector<std::uint32_t>& corner_indices, Vec3 origin) {
  double v = 0;
  for (std::size_t t = 0; t + 2 < corner_indices.size(); t += 3) {
    const Vec3 a = points[corner_indices[t]] - origin, b = points[corner_indices[t + 1]] - origin,
               c = points[corner_indices[t + 2]] - origin;
    v += dot(a, cross(b, c)) / 6.0;
  }
  return v;
}

inline double signed_volume(const TriangleSurface& s) {
  if (s.vertices.empty()) return 0;
  std::vector<std::uint32_t> corners;
  corners.reserve(3 * s.triangles.size());
  for (const Triangle& t : s.triangles) corners.insert(corners.end(), t.begin(), t.end());
  return signed_volume(s.vertices, corners, s.vertices.front());
}

inline double signed_volume(const RenderMesh& m, Vec3 origin) {
  return signed_volume(m.positions, m.indices, origin);
}

}  // namespace adit::test
