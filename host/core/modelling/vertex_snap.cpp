#include "core/modelling/vertex_snap.h"

#include <cmath>

namespace adit::core {

std::optional<Vec3> nearest_vertex_on_ray(const std::vector<Vec3>& candidates, Vec3 eye,
                                          Vec3 direction, double max_angle) {
  const double length = norm(direction);
  if (!(length > 0.0) || !(max_angle > 0.0)) return std::nullopt;
  const Vec3 d = (1.0 / length) * direction;
  std::optional<Vec3> best;
  double best_angle = max_angle, best_depth = 0.0;
  for (const Vec3& p : candidates) {
    const Vec3 to = p - eye;
    const double depth = dot(to, d);
    if (!(depth > 0.0)) continue;  // behind the eye (or NaN)
    const Vec3 off = to - depth * d;
    // atan2 stays accurate for small angles, where acos of a dot does not.
    const double angle = std::atan2(norm(off), depth);
    if (!std::isfinite(angle) || angle > max_angle) continue;
    // Angles equal but for rounding (1e-9 relative) are a tie.
    const bool tie = best && std::fabs(angle - best_angle) <= 1e-9 * best_angle;
    if (best && (tie ? depth >= best_depth : angle > best_angle)) continue;
    best = p;
    best_angle = angle;
    best_depth = depth;
  }
  return best;
}

}  // namespace adit::core
