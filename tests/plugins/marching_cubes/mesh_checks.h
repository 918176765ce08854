// Topology and measure checks on triangle meshes shared by the tests.
#pragma once

#include <adit/render_geometry.h>

#include "signed_volume.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace adit::test {

inline double triangle_area(const RenderMesh& m, std::size_t t) {
  const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
  const Vec3 n = cross(b - a, c - a);
  return 0.5 * std::sqrt(dot(n, n));
}

inline double surface_area(const RenderMesh& m) {
  double area = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) area += triangle_area(m, t);
  return area;
}


struct EdgeUse {
  int forward = 0, backward = 0;
};

// Directed-edge counts keyed by the unordered vertex pair (low, high).
inline std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edge_uses(const RenderMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> uses;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const auto a = m.indices[t + e], b = m.indices[t + (e + 1) % 3];
      if (a < b) ++uses[{a, b}].forward;
      else ++uses[{b, a}].backward;
    }
  return uses;
}

}  // namespace adit::test
