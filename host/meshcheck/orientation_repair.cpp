// Reorientation: make triangle windings agree across each two-triangle edge
// (breadth-first from the lowest triangle of each part), then flip every
// closed part whose signed volume is negative, so normals point from the
// opening into the rock.
#include "mesh_check_parts.h"

#include <algorithm>
#include <map>
#include <queue>
#include <utility>

namespace adit::core {

namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

bool runs(const Triangle& t, std::uint32_t from, std::uint32_t to) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == from && t[(k + 1) % 3] == to) return true;
  return false;
}

std::size_t orient_surface(TriangleSurface& s) {
  const auto n = s.vertices.size();
  std::map<EdgeKey, std::vector<std::uint32_t>> users;
  std::vector<bool> valid(s.triangles.size(), false);
  for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
    const Triangle& t = s.triangles[ti];
    if (t[0] >= n || t[1] >= n || t[2] >= n || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    valid[ti] = true;
    for (int k = 0; k < 3; ++k)
      users[std::minmax(t[k], t[(k + 1) % 3])].push_back(ti);
  }
  std::vector<bool> flipped(s.triangles.size(), false), seen(s.triangles.size(), false);
  std::size_t flips = 0;
  for (std::uint32_t start = 0; start < s.triangles.size(); ++start) {
    if (!valid[start] || seen[start]) continue;
    std::vector<std::uint32_t> part{start};
    bool closed = true;
    std::queue<std::uint32_t> queue;
    queue.push(start);
    seen[start] = true;
    while (!queue.empty()) {
      std::uint32_t ti = queue.front();
      queue.pop();
      const Triangle& t = s.triangles[ti];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t from = t[k], to = t[(k + 1) % 3];
        const auto& around = users[std::minmax(from, to)];
        if (around.size() != 2) {
          closed = false;
          continue;
        }
        const std::uint32_t other = around[0] == ti ? around[1] : around[0];
        if (seen[other]) continue;
        seen[other] = true;
        // a consistent neighbour runs the shared edge the other way
        if (runs(s.triangles[other], from, to)) {
          std::swap(s.triangles[other][1], s.triangles[other][2]);
          flipped[other] = !flipped[other];
        }
        part.push_back(other);
        queue.push(other);
      }
    }
    if (closed && meshcheck::signed_volume(s, part) < 0)
      for (std::uint32_t ti : part) {
        std::swap(s.triangles[ti][1], s.triangles[ti][2]);
        flipped[ti] = !flipped[ti];
      }
  }
  for (bool f : flipped) flips += f;
  return flips;
}

}  // namespace

std::size_t orient_into_rock(std::vector<TriangleSurface>& surfaces) {
  std::size_t flips = 0;
  for (TriangleSurface& s : surfaces) flips += orient_surface(s);
  return flips;
}

}  // namespace adit::core
