#include "glyph_shapes.h"

#include <cmath>
#include <vector>

namespace adit::tensor_glyphs {
namespace {

// A surface of revolution about x through the profile (x, radius) points,
// closed when the profile starts and ends on the axis (radius 0).
RenderMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments) {
  RenderMesh m;
  auto ring_point = [&](double x, double r, int s) {
    const double a = 2 * M_PI * s / segments;
    return Vec3{x, r * std::cos(a), r * std::sin(a)};
  };
  for (std::size_t n = 0; n + 1 < profile.size(); ++n) {
    const auto [x0, r0] = profile[n];
    const auto [x1, r1] = profile[n + 1];
    const double dx = x1 - x0, dr = r1 - r0;
    const double length = std::hypot(dx, dr);
    if (length == 0) continue;
    // Normal of the profile segment, rotated with the ring.
    const double nx = -dr / length, nr = dx / length;
    for (int s = 0; s < segments; ++s) {
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      for (int c = 0; c < 4; ++c) {
        const int ss = s + (c == 1 || c == 2);
        const bool far = c >= 2;
        const double a = 2 * M_PI * ss / segments;
        m.positions.push_back(ring_point(far ? x1 : x0, far ? r1 : r0, ss));
        m.normals.push_back({nx, nr * std::cos(a), nr * std::sin(a)});
      }
      // Quad (near s, near s+1, far s+1, far s): this winding faces the
      // profile's left normal (-dr, dx), outwards for our left-to-right profiles.
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return m;
}

}  // namespace

RenderMesh unit_plate() {
  RenderMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-0.5, 0.5}) {
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      double n[3] = {0, 0, 0};
      n[axis] = side > 0 ? 1 : -1;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (auto [a, b] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
        double p[3];
        p[axis] = side;
        p[u] = a;
        p[v] = b;
        m.positions.push_back({p[0], p[1], p[2]});
        m.normals.push_back({n[0], n[1], n[2]});
      }
      // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
      if (side > 0) m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  return m;
}

RenderMesh double_arrow(int segments) {
  return revolve({{-0.5, 0.0}, {-0.3, 0.5}, {-0.3, 0.2}, {0.3, 0.2}, {0.3, 0.5}, {0.5, 0.0}}, segments);
}

RenderMesh single_arrow(int segments) {
  return revolve({{0.0, 0.0}, {0.0, 0.15}, {0.7, 0.15}, {0.7, 0.5}, {1.0, 0.0}}, segments);
}

}  // namespace adit::tensor_glyphs
