// Shape measures of one triangle, as check_mesh() rates them, for callers
// that need a value per triangle (defect texts, colouring by quality).
//
// Aspect ratio: sqrt(3) L^2 / (4 A), L the longest edge, A the area (1 for
// an equilateral triangle, infinite for a degenerate one). Minimum angle in
// degrees (60 for an equilateral triangle, 0 for a degenerate one).
#pragma once

#include <adit/geometry.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::core {

inline double triangle_aspect_ratio(Vec3 p, Vec3 q, Vec3 r) {
  const Vec3 e0 = q - p, e1 = r - q, e2 = p - r;
  const double longest_squared = std::max({dot(e0, e0), dot(e1, e1), dot(e2, e2)});
  const Vec3 n = cross(e0, e2);
  const double twice_area = norm(n);
  if (!(twice_area > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(3.0) * longest_squared / (2.0 * twice_area);
}

inline double triangle_min_angle_deg(Vec3 p, Vec3 q, Vec3 r) {
  const Vec3 corner[3] = {p, q, r};
  double smallest = 180;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = corner[(k + 1) % 3] - corner[k], b = corner[(k + 2) % 3] - corner[k];
    const Vec3 n = cross(a, b);
    smallest = std::min(smallest, std::atan2(norm(n), dot(a, b)) * 180.0 / 3.14159265358979323846);
  }
  return smallest;
}

// The smallest angle a triangle within `aspect_limit` can have: the best
// triangle with minimum angle a is isosceles with apex a, whose aspect ratio
// is sqrt(3) / (2 sin a). So every triangle with a smaller minimum angle is
// over the limit (16.8 degrees for the default limit 3).
inline double min_angle_for_aspect_limit(double aspect_limit) {
  const double s = std::sqrt(3.0) / (2.0 * std::max(aspect_limit, 1.0));
  return std::asin(std::min(s, 1.0)) * 180.0 / 3.14159265358979323846;
}

}  // namespace adit::core
