#include "wall_section.h"

#include <algorithm>
#include <cmath>

namespace adit::cutting_plane {

PlaneFrame plane_frame(const Plane& plane) {
  PlaneFrame f;
  f.normal = plane.normal;
  plane_axes(plane.normal, f.u, f.v);
  f.origin = plane.position * plane.normal;
  return f;
}

std::vector<Point2> box_section(const PlaneFrame& frame, Vec3 lo, Vec3 hi) {
  // A square in the plane surely holding the box's section, clipped by the
  // six faces of the box in turn.
  const Vec3 centre = 0.5 * (lo + hi);
  const double reach = norm(hi - lo) + norm(centre - frame.origin) + 1.0;
  const Point2 c = frame.coordinates(centre);
  std::vector<Vec3> poly;
  for (const auto& [da, db] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    poly.push_back(frame.point(c[0] + da * reach, c[1] + db * reach));
  const double bounds[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
  for (int face = 0; face < 6 && poly.size() >= 3; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 == 0 ? 1.0 : -1.0;
    auto inside = [&](const Vec3& p) {
      return sign * ((axis == 0 ? p.x : axis == 1 ? p.y : p.z) - bounds[face]);
    };
    std::vector<Vec3> out;
    for (std::size_t n = 0; n < poly.size(); ++n) {
      const Vec3& a = poly[n];
      const Vec3& b = poly[(n + 1) % poly.size()];
      const double fa = inside(a), fb = inside(b);
      if (fa >= 0) out.push_back(a);
      if ((fa >= 0) != (fb >= 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
    }
    poly = std::move(out);
  }
  std::vector<Point2> result;
  if (poly.size() < 3) return result;
  for (const Vec3& p : poly) {
    const Point2 q = frame.coordinates(p);
    // Corners that clipping made twice.
    if (result.empty() ||
        std::hypot(q[0] - result.back()[0], q[1] - result.back()[1]) > 1e-12 * reach)
      result.push_back(q);
  }
  if (result.size() > 1 && std::hypot(result.front()[0] - result.back()[0],
                                      result.front()[1] - result.back()[1]) <= 1e-12 * reach)
    result.pop_back();
  if (result.size() < 3) result.clear();
  return result;
}

namespace {

// Clips the segment to the convex counter-clockwise polygon (Cyrus-Beck);
// false when nothing is left.
bool clip_to_polygon(Segment2& s, const std::vector<Point2>& polygon) {
  double t0 = 0, t1 = 1;
  const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
  for (std::size_t n = 0; n < polygon.size(); ++n) {
    const Point2& p = polygon[n];
    const Point2& q = polygon[(n + 1) % polygon.size()];
    // Inward normal of a counter-clockwise edge: (-ey, ex).
    const double nx = -(q[1] - p[1]), ny = q[0] - p[0];
    const double at_a = nx * (s.a[0] - p[0]) + ny * (s.a[1] - p[1]);
    const double rate = nx * dx + ny * dy;
    if (rate == 0) {
      if (at_a < 0) return false;
      continue;
    }
    const double t = -at_a / rate;
    if (rate > 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  // Ends inside stay bit for bit, so the cuts of neighbouring triangles
  // still meet exactly.
  const Segment2 full = s;
  if (t0 > 0) s.a = {full.a[0] + t0 * dx, full.a[1] + t0 * dy};
  if (t1 < 1) s.b = {full.a[0] + t1 * dx, full.a[1] + t1 * dy};
  return t1 > t0;
}

}  // namespace

std::vector<Segment2> wall_section(const PlaneFrame& frame,
                                   const std::vector<TriangleSurface>& walls,
                                   const std::vector<Point2>& polygon) {
  std::vector<Segment2> segments;
  if (polygon.size() < 3) return segments;
  const double offset = dot(frame.origin, frame.normal);
  std::vector<double> height;
  for (const TriangleSurface& wall : walls) {
    height.resize(wall.vertices.size());
    for (std::size_t n = 0; n < wall.vertices.size(); ++n)
      height[n] = dot(frame.normal, wall.vertices[n]) - offset;
    // The crossing of edge (i, j), the same whichever triangle asks.
    auto crossing = [&](std::uint32_t i, std::uint32_t j) {
      if (j < i) std::swap(i, j);
      const double t = height[i] / (height[i] - height[j]);
      const Vec3 p = wall.vertices[i] + t * (wall.vertices[j] - wall.vertices[i]);
      const Point2 q = frame.coordinates(p);
      return q;
    };
    for (const Triangle& t : wall.triangles) {
      bool above[3];
      int count = 0;
      for (int k = 0; k < 3; ++k) count += above[k] = height[t[k]] >= 0;
      if (count == 0 || count == 3) continue;
      Point2 ends[2];
      int found = 0;
      for (int k = 0; k < 3; ++k)
        if (above[k] != above[(k + 1) % 3]) ends[found++] = crossing(t[k], t[(k + 1) % 3]);
      Segment2 s{ends[0], ends[1]};
      if (s.a == s.b) continue;  // the cut passes through a vertex only
      if (clip_to_polygon(s, polygon)) segments.push_back(s);
    }
  }
  return segments;
}

}  // namespace adit::cutting_plane
