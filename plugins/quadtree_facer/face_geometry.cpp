#include "face_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::facer {

Point2 FacePlane::to_plane(Vec3 p) const {
  const Vec3 d = p - origin;
  return {dot(d, axis_u), dot(d, axis_v)};
}

Vec3 FacePlane::to_space(Point2 p) const { return origin + p.x * axis_u + p.y * axis_v; }

FacePlane make_plane(Vec3 origin, Vec3 n) {
  // Seed the in-plane axis with the world axis least aligned with n.
  const Vec3 seed = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                        ? Vec3{1, 0, 0}
                        : (std::abs(n.y) <= std::abs(n.z) ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  Vec3 u = cross(n, seed);
  u = (1.0 / norm(u)) * u;
  return {origin, u, cross(n, u), n};
}

namespace {

// Odd-parity rule for one loop: count crossings of the ray to +x.
bool inside(const Loop2& loop, Point2 p) {
  bool in = false;
  const std::size_t n = loop.points.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2 a = loop.points[i], b = loop.points[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

int region_code(const std::vector<Loop2>& loops, Point2 p) {
  bool in[2] = {false, false};
  for (const Loop2& loop : loops) {
    if (inside(loop, p)) in[loop.side] = !in[loop.side];
  }
  if (in[0] == in[1]) return 0;
  return in[0] ? 1 : 2;
}

double distance_to_boundary(const std::vector<Loop2>& loops, Point2 p, double* segment_length) {
  double best = std::numeric_limits<double>::infinity();
  for (const Loop2& loop : loops) {
    const std::size_t n = loop.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 a = loop.points[i], b = loop.points[(i + 1) % n];
      const double d = segment_distance(p, a, b);
      if (d < best) {
        best = d;
        if (segment_length) *segment_length = std::hypot(b.x - a.x, b.y - a.y);
      }
    }
  }
  return best;
}

double orient(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace adit::facer
