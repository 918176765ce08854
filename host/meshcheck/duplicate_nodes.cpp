// Nodes of one surface closer than a tolerance relative to the model size,
// found with a hash grid of cell size = tolerance (never all pairs).
#include "mesh_check_parts.h"

#include "core/geometry/point_box.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace adit::core::meshcheck {

namespace {
bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full + (h >> 29);
    h ^= static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull + (h >> 31);
    return static_cast<std::size_t>(h);
  }
};
}  // namespace

void check_duplicate_nodes(const std::vector<TriangleSurface>& surfaces,
                           const MeshCheckOptions& options, MeshCheckReport& report) {
  PointBox box;
  for (const TriangleSurface& s : surfaces)
    for (const Vec3& p : s.vertices) box.add(p);
  if (!box.any) return;
  const double tolerance = options.duplicate_relative_tolerance * box.diagonal();
  // Exact coincidence only when the model is a single point or tolerance 0.
  const double cell = tolerance > 0 ? tolerance : 1.0;
  for (std::uint32_t si = 0; si < surfaces.size(); ++si) {
    const TriangleSurface& s = surfaces[si];
    std::unordered_map<std::array<long long, 3>, std::vector<std::uint32_t>, CellHash> grid;
    grid.reserve(s.vertices.size());
    for (std::uint32_t n = 0; n < s.vertices.size(); ++n) {
      const Vec3 p = s.vertices[n];
      if (!finite(p)) continue;
      const std::array<long long, 3> c{std::llround(std::floor((p.x - box.lo.x) / cell)),
                                       std::llround(std::floor((p.y - box.lo.y) / cell)),
                                       std::llround(std::floor((p.z - box.lo.z) / cell))};
      bool found = false;
      for (long long dx = -1; dx <= 1 && !found; ++dx)
        for (long long dy = -1; dy <= 1 && !found; ++dy)
          for (long long dz = -1; dz <= 1 && !found; ++dz) {
            auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end()) continue;
            for (std::uint32_t other : it->second) {
              Vec3 e = p - s.vertices[other];
              if (norm(e) <= tolerance) {
                ++report.duplicate_count;
                push_limited(report.duplicate_nodes, DuplicateNodes{{si, other}, {si, n}},
                             options.list_limit);
                found = true;
                break;
              }
            }
          }
      grid[c].push_back(n);
    }
  }
}

}  // namespace adit::core::meshcheck
