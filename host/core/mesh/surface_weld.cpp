#include "core/mesh/surface_weld.h"

#include "core/mesh/surface_edges.h"
#include "core/geometry/point_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <unordered_map>

namespace adit::core {

namespace {


}  // namespace

double model_size(const std::vector<TriangleSurface>& parts) {
  PointBox box;
  for (const auto& p : parts)
    for (const Vec3& v : p.vertices) box.add(v);
  return box.diagonal();
}

double weld_tolerance(double size) { return std::max(1e-7 * size, 1e-9); }

TriangleSurface weld_parts(const std::vector<TriangleSurface>& parts, double tolerance,
                           std::size_t* merged_nodes) {
  TriangleSurface out;
  if (!parts.empty()) {
    out.name = parts.front().name;
    out.layer = parts.front().layer;
  }
  // Hash grid of cell `tolerance` about the first node, so the keys stay
  // small at mine coordinates; neighbours in 27 cells are compared.
  Vec3 origin;
  for (const auto& p : parts) {
    if (!p.vertices.empty()) {
      origin = p.vertices.front();
      break;
    }
  }
  const double cell = tolerance > 0 ? tolerance : 1e-12;
  std::map<std::array<long long, 3>, std::vector<std::uint32_t>> grid;
  auto key = [&](Vec3 v) {
    const Vec3 d = v - origin;
    return std::array<long long, 3>{static_cast<long long>(std::floor(d.x / cell)),
                                    static_cast<long long>(std::floor(d.y / cell)),
                                    static_cast<long long>(std::floor(d.z / cell))};
  };
  std::size_t merged = 0;
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const auto& part : parts) {
    std::vector<std::uint32_t> map(part.vertices.size());
    for (std::size_t i = 0; i < part.vertices.size(); ++i) {
      const Vec3 v = part.vertices[i];
      const auto k = key(v);
      std::uint32_t found = UINT32_MAX;
      for (long long dx = -1; dx <= 1 && found == UINT32_MAX; ++dx) {
        for (long long dy = -1; dy <= 1 && found == UINT32_MAX; ++dy) {
          for (long long dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
            auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (it == grid.end()) continue;
            for (std::uint32_t j : it->second) {
              if (norm(out.vertices[j] - v) <= tolerance) {
                found = j;
                break;
              }
            }
          }
        }
      }
      if (found == UINT32_MAX) {
        found = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(v);
        grid[k].push_back(found);
      } else {
        ++merged;
      }
      map[i] = found;
    }
    for (const Triangle& t : part.triangles) {
      const Triangle w{map[t[0]], map[t[1]], map[t[2]]};
      if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
      std::array<std::uint32_t, 3> sorted{w[0], w[1], w[2]};
      std::sort(sorted.begin(), sorted.end());
      if (!seen.insert(sorted).second) continue;
      out.triangles.push_back(w);
    }
  }
  if (merged_nodes) *merged_nodes = merged;
  return out;
}

std::size_t repair_t_junctions(TriangleSurface& s, double tolerance) {
  std::size_t splits = 0;
  for (int round = 0; round < 8; ++round) {
    const std::vector<OpenEdge> open = open_edges(s);
    std::set<std::uint32_t> nodes;
    for (const OpenEdge& e : open) {
      nodes.insert(e.from);
      nodes.insert(e.to);
    }
    std::size_t before = splits;
    std::set<std::size_t> touched;  // one split per triangle per round
    for (const OpenEdge& e : open) {
      if (touched.count(e.triangle)) continue;
      const Vec3 a = s.vertices[e.from], b = s.vertices[e.to];
      const double len = norm(b - a);
      std::uint32_t best = UINT32_MAX;
      double best_t = 0;
      for (std::uint32_t w : nodes) {
        if (w == e.from || w == e.to) continue;
        const Vec3 p = s.vertices[w];
        const double t = dot(p - a, b - a) / (len * len);
        if (t <= 1e-6 || t >= 1 - 1e-6) continue;
        if (norm(a + t * (b - a) - p) > std::max(tolerance, 1e-9 * len)) continue;
        if (best == UINT32_MAX || std::abs(t - 0.5) < std::abs(best_t - 0.5)) {
          best = w;
          best_t = t;
        }
      }
      if (best == UINT32_MAX) continue;
      Triangle& t = s.triangles[e.triangle];
      int k = 0;
      while (!(t[k] == e.from && t[(k + 1) % 3] == e.to)) ++k;
      const std::uint32_t c = t[(k + 2) % 3];
      t = {e.from, best, c};
      s.triangles.push_back({best, e.to, c});
      touched.insert(e.triangle);
      ++splits;
    }
    if (splits == before) break;
  }
  return splits;
}

std::size_t orient_outward(TriangleSurface& s, std::vector<bool>* reversed) {
  const std::size_t n = s.triangles.size();
  std::vector<bool> flip(n, false);
  // Undirected edge -> triangles using it.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> users;
  for (std::uint32_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) users[std::minmax(s.triangles[t][k], s.triangles[t][(k + 1) % 3])].push_back(t);
  }
  auto has_directed = [&](const Triangle& t, std::uint32_t a, std::uint32_t b) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] == a && t[(k + 1) % 3] == b) return true;
    }
    return false;
  };
  std::vector<int> component(n, -1);
  std::size_t flipped = 0;
  int components = 0;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<std::uint32_t> members;
    std::queue<std::uint32_t> queue;
    queue.push(seed);
    component[seed] = components;
    bool closed = true;
    while (!queue.empty()) {
      const std::uint32_t t = queue.front();
      queue.pop();
      members.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
        const auto& list = users[std::minmax(a, b)];
        if (list.size() != 2) {
          closed = false;  // open or non-manifold: do not propagate across
          continue;
        }
        const std::uint32_t u = list[0] == t ? list[1] : list[0];
        if (component[u] >= 0) continue;
        // A neighbour agreeing with t uses the shared edge as b -> a.
        if (has_directed(s.triangles[u], a, b)) {
          std::swap(s.triangles[u][1], s.triangles[u][2]);
          flip[u] = true;
          ++flipped;
        }
        component[u] = components;
        queue.push(u);
      }
    }
    if (closed) {
      const Vec3 o = s.vertices[s.triangles[seed][0]];
      double volume = 0;
      for (std::uint32_t t : members) {
        const Triangle& tri = s.triangles[t];
        volume += dot(s.vertices[tri[0]] - o, cross(s.vertices[tri[1]] - o, s.vertices[tri[2]] - o));
      }
      if (volume < 0) {
        for (std::uint32_t t : members) {
          std::swap(s.triangles[t][1], s.triangles[t][2]);
          flip[t] = !flip[t];
        }
        flipped = 0;
        for (bool f : flip) flipped += f;
      }
    }
    ++components;
  }
  if (reversed) *reversed = flip;
  flipped = 0;
  for (bool f : flip) flipped += f;
  return flipped;
}

}  // namespace adit::core
