// Index validity, finite coordinates, degenerate triangles, aspect ratio
// and minimum angle, with the worst elements ranked.
#include "mesh_check_parts.h"

#include <algorithm>
#include <cmath>

namespace adit::core::meshcheck {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Ranks by `value`, worst first (`larger_is_worse`), ties by reference so
// the list is deterministic.
void keep_worst(std::vector<RankedTriangle>& all, std::size_t count, bool larger_is_worse,
                std::vector<RankedTriangle>& out) {
  auto worse = [&](const RankedTriangle& a, const RankedTriangle& b) {
    if (a.value != b.value) return larger_is_worse ? a.value > b.value : a.value < b.value;
    if (a.triangle.surface != b.triangle.surface) return a.triangle.surface < b.triangle.surface;
    return a.triangle.triangle < b.triangle.triangle;
  };
  count = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + count, all.end(), worse);
  out.assign(all.begin(), all.begin() + count);
}

}  // namespace

void check_quality(const std::vector<TriangleSurface>& surfaces, const MeshCheckOptions& options,
                   MeshCheckReport& report, Usable& usable) {
  std::vector<RankedTriangle> aspects, angles;
  usable.assign(surfaces.size(), {});
  report.max_aspect_ratio = 0;
  report.min_angle_deg = 180;
  for (std::uint32_t si = 0; si < surfaces.size(); ++si) {
    const TriangleSurface& s = surfaces[si];
    std::vector<bool> finite_node(s.vertices.size());
    for (std::uint32_t n = 0; n < s.vertices.size(); ++n) {
      finite_node[n] = finite(s.vertices[n]);
      if (!finite_node[n]) {
        ++report.nonfinite_count;
        push_limited(report.nonfinite_nodes, MeshNodeRef{si, n}, options.list_limit);
      }
    }
    usable[si].assign(s.triangles.size(), false);
    for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
      const Triangle& t = s.triangles[ti];
      const MeshTriangleRef ref{si, ti};
      if (t[0] >= s.vertices.size() || t[1] >= s.vertices.size() || t[2] >= s.vertices.size()) {
        ++report.invalid_count;
        push_limited(report.invalid_triangles, ref, options.list_limit);
        continue;
      }
      if (!finite_node[t[0]] || !finite_node[t[1]] || !finite_node[t[2]]) continue;
      const Vec3 p = s.vertices[t[0]], q = s.vertices[t[1]], r = s.vertices[t[2]];
      const Vec3 e[3] = {q - p, r - q, p - r};
      const double l[3] = {norm(e[0]), norm(e[1]), norm(e[2])};
      const double longest = std::max({l[0], l[1], l[2]});
      const double twice_area = norm(cross(e[0], e[2]));
      // Repeated nodes, or an area at rounding level relative to the size
      // (aspect ratio beyond ~1e11): no shape to speak of.
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(twice_area > 1e-12 * longest * longest)) {
        ++report.degenerate_count;
        push_limited(report.degenerate_triangles, ref, options.list_limit);
        continue;
      }
      usable[si][ti] = true;
      const double aspect = std::sqrt(3.0) * longest * longest / (2.0 * twice_area);
      double min_angle = 180;
      for (int k = 0; k < 3; ++k) {
        // angle at corner k between the edges leaving it
        Vec3 a = e[k], b = -1.0 * e[(k + 2) % 3];
        min_angle = std::min(min_angle, std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / kPi);
      }
      aspects.push_back({ref, aspect});
      angles.push_back({ref, min_angle});
      report.max_aspect_ratio = std::max(report.max_aspect_ratio, aspect);
      report.min_angle_deg = std::min(report.min_angle_deg, min_angle);
      if (aspect > options.max_aspect_ratio) {
        ++report.over_limit_count;
        push_limited(report.aspect_ratio_over_limit, ref, options.list_limit);
      }
    }
  }
  if (aspects.empty()) report.min_angle_deg = 0;
  keep_worst(aspects, options.worst_count, true, report.worst_aspect_ratio);
  keep_worst(angles, options.worst_count, false, report.worst_min_angle);
}

}  // namespace adit::core::meshcheck
