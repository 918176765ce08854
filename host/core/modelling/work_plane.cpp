#include "core/modelling/work_plane.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adit::core {
namespace {

Vec3 enu(const Axes& axes, double east, double north, double up) { return from_enu(axes, {east, north, up}); }


std::string metres(double value) {
  std::ostringstream out;
  out << value << " m";
  return out.str();
}

}  // namespace

std::array<double, 2> WorkPlane::coordinates(Vec3 p) const {
  const Vec3 d = p - origin;
  return {dot(d, u), dot(d, v)};
}

Vec3 WorkPlane::project(Vec3 p) const {
  const auto [s, t] = coordinates(p);
  return point(s, t);
}

WorkPlane plan_plane(const Axes& axes, double elevation) {
  return {"plan at " + metres(elevation), enu(axes, 0, 0, elevation), enu(axes, 1, 0, 0), enu(axes, 0, 1, 0)};
}

WorkPlane north_south_section(const Axes& axes, Vec3 through) {
  const double east = to_enu(axes, through).x;
  return {"north-south section at east " + metres(east), enu(axes, east, 0, 0), enu(axes, 0, 1, 0),
          enu(axes, 0, 0, 1)};
}

WorkPlane east_west_section(const Axes& axes, Vec3 through) {
  const double north = to_enu(axes, through).y;
  return {"east-west section at north " + metres(north), enu(axes, 0, north, 0), enu(axes, 1, 0, 0),
          enu(axes, 0, 0, 1)};
}

std::optional<WorkPlane> polyline_plane(const Axes& axes, const std::vector<Vec3>& points, Vec3 through) {
  if (points.size() < 3) return std::nullopt;
  // Newell's normal of the points taken as a closed loop, about the first
  // point (accurate at mine coordinates).
  const Vec3 o = points.front();
  Vec3 n{0, 0, 0};
  double extent = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 a = points[i] - o, b = points[(i + 1) % points.size()] - o;
    n = n + cross(a, b);
    extent = std::max(extent, norm(a));
  }
  const double length = norm(n);
  if (!(extent > 0) || !(length > 1e-12 * extent * extent) || !std::isfinite(length)) return std::nullopt;
  n = (1.0 / length) * n;
  for (const Vec3& p : points)
    if (std::fabs(dot(p - o, n)) > 1e-6 * extent) return std::nullopt;
  const Vec3 up = to_enu(axes, n);
  const double tolerance = 1e-9;
  if (std::fabs(std::fabs(up.z) - 1.0) < tolerance) return plan_plane(axes, to_enu(axes, through).z);
  if (std::fabs(std::fabs(up.x) - 1.0) < tolerance) return north_south_section(axes, through);
  if (std::fabs(std::fabs(up.y) - 1.0) < tolerance) return east_west_section(axes, through);
  return plane_through(axes, through, n);
}

WorkPlane plane_through(const Axes& axes, Vec3 point, Vec3 normal) {
  const double n_length = norm(normal);
  if (!(n_length > 0) || !std::isfinite(n_length)) throw Error("work plane: the normal must be a non-zero vector");
  const Vec3 n = (1.0 / n_length) * normal;
  // u horizontal (square to up and to n); for a horizontal plane, east.
  Vec3 u = cross(enu(axes, 0, 0, 1), n);
  if (norm(u) < 1e-9) u = enu(axes, 1, 0, 0);
  u = u - dot(u, n) * n;
  u = (1.0 / norm(u)) * u;
  return {"plane through a point", point, u, cross(n, u)};
}

std::optional<Vec3> intersect(const WorkPlane& plane, Vec3 eye, Vec3 direction) {
  const Vec3 n = plane.normal();
  const double along = dot(direction, n);
  // Parallel to within rounding of a unit direction: no usable point.
  if (std::abs(along) <= 1e-12 * norm(direction)) return std::nullopt;
  const double k = dot(plane.origin - eye, n) / along;
  if (!(k > 0) || !std::isfinite(k)) return std::nullopt;
  // Projected, so the point lies on the plane to rounding even far away.
  return plane.project(eye + k * direction);
}

Vec3 snap_to_grid(const WorkPlane& plane, Vec3 p, double spacing) {
  auto [s, t] = plane.coordinates(p);
  if (spacing > 0) {
    s = spacing * std::round(s / spacing);
    t = spacing * std::round(t / spacing);
  }
  return plane.point(s, t);
}

std::vector<GridLine> grid_lines(const WorkPlane& plane, Vec3 centre, double half_extent, double spacing,
                                 int max_lines) {
  std::vector<GridLine> lines;
  if (!(spacing > 0) || !(half_extent > 0) || max_lines < 1) return lines;
  half_extent = std::min(half_extent, spacing * 0.5 * (max_lines - 1));
  const auto [cs, ct] = plane.coordinates(centre);
  const double s0 = cs - half_extent, s1 = cs + half_extent, t0 = ct - half_extent, t1 = ct + half_extent;
  const long long i0 = static_cast<long long>(std::ceil(s0 / spacing)), i1 = static_cast<long long>(std::floor(s1 / spacing));
  const long long j0 = static_cast<long long>(std::ceil(t0 / spacing)), j1 = static_cast<long long>(std::floor(t1 / spacing));
  for (long long i = i0; i <= i1; ++i)
    lines.push_back({plane.point(i * spacing, t0), plane.point(i * spacing, t1), i % 10 == 0});
  for (long long j = j0; j <= j1; ++j)
    lines.push_back({plane.point(s0, j * spacing), plane.point(s1, j * spacing), j % 10 == 0});
  return lines;
}

}  // namespace adit::core
