// Open, non-manifold and inconsistently directed edges, and the orientation
// of each closed connected part (signed volume).
#include "mesh_check_parts.h"

#include <algorithm>
#include <numeric>

namespace adit::core::meshcheck {

namespace {

struct HalfEdge {
  std::uint32_t a, b;      // a < b
  bool forward;            // the triangle runs a -> b
  std::uint32_t triangle;
  bool operator<(const HalfEdge& o) const {
    if (a != o.a) return a < o.a;
    if (b != o.b) return b < o.b;
    return triangle < o.triangle;
  }
};

bool topologically_valid(const TriangleSurface& s, const Triangle& t) {
  const auto n = s.vertices.size();
  return t[0] < n && t[1] < n && t[2] < n && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t x, std::uint32_t y) {
    x = find(x), y = find(y);
    if (x != y) parent[std::max(x, y)] = std::min(x, y);
  }
};

}  // namespace

double signed_volume(const TriangleSurface& s, const std::vector<std::uint32_t>& triangles) {
  if (triangles.empty()) return 0;
  // Relative to one of its nodes: at mine coordinates (1e6 m) the plain
  // origin-based sum loses most digits to cancellation.
  const Vec3 o = s.vertices[s.triangles[triangles[0]][0]];
  double v = 0;
  for (std::uint32_t ti : triangles) {
    const Triangle& t = s.triangles[ti];
    v += dot(s.vertices[t[0]] - o, cross(s.vertices[t[1]] - o, s.vertices[t[2]] - o));
  }
  return v / 6.0;
}

void check_edges(const std::vector<TriangleSurface>& surfaces, const Usable& usable,
                 const MeshCheckOptions& options, MeshCheckReport& report) {
  for (std::uint32_t si = 0; si < surfaces.size(); ++si) {
    const TriangleSurface& s = surfaces[si];
    std::vector<HalfEdge> edges;
    edges.reserve(3 * s.triangles.size());
    for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
      const Triangle& t = s.triangles[ti];
      if (!topologically_valid(s, t)) continue;
      for (int k = 0; k < 3; ++k) {
        std::uint32_t from = t[k], to = t[(k + 1) % 3];
        edges.push_back({std::min(from, to), std::max(from, to), from < to, ti});
      }
    }
    std::sort(edges.begin(), edges.end());
    UnionFind parts(s.triangles.size());
    std::vector<bool> part_is_open(s.triangles.size(), false);
    bool inconsistent = false;
    std::vector<MeshEdge> open_here;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
      const MeshEdge edge{si, edges[i].a, edges[i].b, static_cast<std::uint32_t>(j - i)};
      if (j - i == 1) {
        ++report.open_edge_count;
        push_limited(report.open_edges, edge, options.list_limit);
        open_here.push_back(edge);
        part_is_open[edges[i].triangle] = true;
      } else if (j - i > 2) {
        ++report.nonmanifold_edge_count;
        push_limited(report.nonmanifold_edges, edge, options.list_limit);
        for (std::size_t k = i; k < j; ++k) part_is_open[edges[k].triangle] = true;
      } else {
        parts.join(edges[i].triangle, edges[i + 1].triangle);
        if (edges[i].forward == edges[i + 1].forward) {
          ++report.inconsistent_edge_count;
          push_limited(report.inconsistent_edges, edge, options.list_limit);
          inconsistent = true;
        }
      }
      i = j;
    }
    for (OpenBoundary& boundary : chain_open_edges(si, open_here)) {
      ++report.open_boundary_count;
      if (report.open_boundaries.size() < options.list_limit) report.open_boundaries.push_back(std::move(boundary));
    }
    // Each closed connected part must enclose positive volume.
    std::vector<std::vector<std::uint32_t>> members(s.triangles.size());
    std::vector<bool> open_root(s.triangles.size(), false);
    for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
      if (!topologically_valid(s, s.triangles[ti])) continue;
      std::uint32_t root = parts.find(ti);
      members[root].push_back(ti);
      if (part_is_open[ti]) open_root[root] = true;
    }
    bool negative = false;
    for (std::uint32_t root = 0; root < members.size(); ++root) {
      if (members[root].empty() || open_root[root]) continue;
      bool all_usable = std::all_of(members[root].begin(), members[root].end(),
                                    [&](std::uint32_t ti) { return usable[si][ti]; });
      if (all_usable && signed_volume(s, members[root]) <= 0) negative = true;
    }
    if (inconsistent || negative) report.misoriented_surfaces.push_back(si);
  }
  report.closed = report.open_edge_count == 0 && report.nonmanifold_edge_count == 0;
}

}  // namespace adit::core::meshcheck
