#include "core/mesh/boundary_loops.h"

#include "core/mesh/surface_edges.h"

#include <adit/error.h>

#include <map>

namespace adit::core {

std::vector<Polyline> open_boundary_loops(const TriangleSurface& surface, const std::string& what) {
  const std::vector<OpenEdge> edges = open_edges(surface);
  // Outgoing open edges by start node; a node where two loops touch has
  // two, taken in edge order (still closed loops, each used once).
  std::multimap<std::uint32_t, std::size_t> leaving;
  for (std::size_t e = 0; e < edges.size(); ++e) leaving.emplace(edges[e].from, e);
  std::vector<bool> used(edges.size(), false);
  std::vector<Polyline> loops;
  for (std::size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    Polyline loop;
    loop.closed = true;
    std::size_t e = first;
    while (true) {
      used[e] = true;
      loop.points.push_back(surface.vertices[edges[e].from]);
      const std::uint32_t next = edges[e].to;
      if (next == edges[first].from) break;
      std::size_t found = edges.size();
      const auto range = leaving.equal_range(next);
      for (auto it = range.first; it != range.second; ++it)
        if (!used[it->second]) {
          found = it->second;
          break;
        }
      if (found == edges.size())
        throw Error(what + ": its open edges do not form closed loops (the part is not consistently oriented)");
      e = found;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

Vec3 centroid(const Polyline& line) {
  Vec3 sum;
  for (const Vec3& p : line.points) sum = sum + p;
  return line.points.empty() ? sum : (1.0 / static_cast<double>(line.points.size())) * sum;
}

}  // namespace adit::core
