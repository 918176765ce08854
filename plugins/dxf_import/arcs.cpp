#include "arcs.h"

#include <algorithm>
#include <cmath>

namespace adit::dxf {

namespace {
const double kPi = std::acos(-1.0);
}

int arc_segments(double radius, double sweep_rad, const ArcSampling& sampling, int minimum) {
  double n = minimum;
  if (sampling.tolerance > 0 && sampling.tolerance < radius) {
    const double step = 2.0 * std::acos(1.0 - sampling.tolerance / radius);
    n = std::max(n, std::ceil(std::abs(sweep_rad) / step));
  }
  return static_cast<int>(std::min<double>(std::max(n, 1.0), std::max(sampling.max_segments, minimum)));
}

std::vector<Vec3> bulge_points(Vec3 p0, Vec3 p1, double bulge, const ArcSampling& sampling) {
  const double dx = p1.x - p0.x, dy = p1.y - p0.y;
  const double chord = std::hypot(dx, dy);
  if (bulge == 0 || chord == 0) return {};
  const double theta = 4.0 * std::atan(std::abs(bulge));  // included angle, (0, 2 pi)
  const double radius = chord / (2.0 * std::sin(theta / 2.0));
  // Centre: from the chord midpoint along the left normal (for a
  // counter-clockwise arc) by r cos(theta / 2), negative beyond a half circle.
  const double side = bulge > 0 ? 1.0 : -1.0;
  const double offset = radius * std::cos(theta / 2.0);
  const double cx = (p0.x + p1.x) / 2 - side * offset * dy / chord;
  const double cy = (p0.y + p1.y) / 2 + side * offset * dx / chord;
  const double a0 = std::atan2(p0.y - cy, p0.x - cx);
  const int n = arc_segments(radius, theta, sampling, 1);
  std::vector<Vec3> points;
  points.reserve(n > 0 ? n - 1 : 0);
  for (int k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double a = a0 + side * theta * t;
    points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), p0.z + t * (p1.z - p0.z)});
  }
  return points;
}

std::vector<Vec3> arc_points(Vec3 centre, double radius, double start_deg, double end_deg,
                             bool full, const ArcSampling& sampling) {
  double a0 = start_deg * kPi / 180, sweep = 2 * kPi;
  if (!full) {
    sweep = std::fmod(end_deg - start_deg, 360.0);
    if (sweep <= 0) sweep += 360.0;
    sweep *= kPi / 180;
  }
  const int n = arc_segments(radius, sweep, sampling, full ? 3 : 1);
  std::vector<Vec3> points;
  const int count = full ? n : n + 1;
  points.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double a = a0 + sweep * k / n;
    points.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a), centre.z});
  }
  return points;
}

}  // namespace adit::dxf
