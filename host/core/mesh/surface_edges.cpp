#include "core/mesh/surface_edges.h"

#include <algorithm>
#include <map>

namespace adit::core {

std::vector<OpenEdge> open_edges(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const Triangle& t : s.triangles) {
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  }
  std::vector<OpenEdge> out;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const Triangle& t = s.triangles[i];
    for (int k = 0; k < 3; ++k) {
      if (uses[std::minmax(t[k], t[(k + 1) % 3])] == 1) out.push_back({t[k], t[(k + 1) % 3], i});
    }
  }
  return out;
}

}  // namespace adit::core
