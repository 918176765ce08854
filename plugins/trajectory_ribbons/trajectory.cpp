#include "trajectory.h"

#include <algorithm>
#include <cmath>

namespace adit::trajectory_ribbons {
namespace {

enum class Probe { Ok, Outside, Hydrostatic };

class DirectionField {
 public:
  DirectionField(const TensorSampler& field, double hydrostatic) : field_(field), hydrostatic_(hydrostatic) {}

  // Unit major direction at p with dot(result, reference) >= 0.
  Probe at(Vec3 p, Vec3 reference, Vec3& direction) const {
    viz::SymTensor t;
    if (!field_.sample(p, t)) return Probe::Outside;
    std::array<double, 3> s;
    direction = major_direction(t, s);
    const double scale = std::max({std::abs(s[0]), std::abs(s[1]), std::abs(s[2])});
    if (s[0] - s[1] <= hydrostatic_ * scale || dot(direction, direction) == 0) return Probe::Hydrostatic;
    if (dot(direction, reference) < 0) direction = -1.0 * direction;
    return Probe::Ok;
  }

 private:
  const TensorSampler& field_;
  double hydrostatic_;
};

// One classical RK4 step of length h; every stage aligned with `reference`.
Probe rk4(const DirectionField& f, Vec3 p, Vec3 reference, double h, Vec3& out) {
  Vec3 k1, k2, k3, k4;
  Probe r;
  if ((r = f.at(p, reference, k1)) != Probe::Ok) return r;
  if ((r = f.at(p + (0.5 * h) * k1, reference, k2)) != Probe::Ok) return r;
  if ((r = f.at(p + (0.5 * h) * k2, reference, k3)) != Probe::Ok) return r;
  if ((r = f.at(p + h * k3, reference, k4)) != Probe::Ok) return r;
  out = p + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return Probe::Ok;
}

TrajectoryPoint point_at(const TensorSampler& field, Vec3 p, Vec3 direction) {
  viz::SymTensor t;
  field.sample(p, t);
  TrajectoryPoint point{p, viz::principal_stresses(t)};
  if (dot(point.principal.axes[0], direction) < 0) {
    point.principal.axes[0] = -1.0 * point.principal.axes[0];
    point.principal.axes[2] = -1.0 * point.principal.axes[2];  // stays right-handed
  }
  return point;
}

}  // namespace

std::vector<TrajectoryPoint> trace(const TensorSampler& field, Vec3 seed, Vec3 direction,
                                   const TrajectorySettings& settings, StopReason* reason) {
  const DirectionField f(field, settings.hydrostatic);
  std::vector<TrajectoryPoint> points;
  StopReason stop = StopReason::Length;
  Vec3 d;
  switch (f.at(seed, direction, d)) {
    case Probe::Outside: stop = StopReason::Bounds; break;
    case Probe::Hydrostatic: stop = StopReason::Hydrostatic; break;
    case Probe::Ok: break;
  }
  if (stop != StopReason::Length) {
    if (reason) *reason = stop;
    return points;
  }
  points.push_back(point_at(field, seed, d));
  Vec3 p = seed;
  double h = std::clamp(settings.initial_step, settings.min_step, settings.max_step);
  double length = 0;
  for (int n = 0;; ++n) {
    if (n >= settings.max_steps) { stop = StopReason::Steps; break; }
    if (length >= settings.max_length) { stop = StopReason::Length; break; }
    h = std::min(h, settings.max_length - length);
    // Step doubling: one step of h against two of h/2; accept the latter.
    Vec3 whole, half, twice;
    Probe r = rk4(f, p, d, h, whole);
    if (r == Probe::Ok) r = rk4(f, p, d, 0.5 * h, half);
    if (r == Probe::Ok) r = rk4(f, half, d, 0.5 * h, twice);
    if (r != Probe::Ok) {
      // Near the edge of the rock or a hydrostatic zone: creep up to it.
      if (h > settings.min_step) { h *= 0.5; continue; }
      stop = r == Probe::Outside ? StopReason::Bounds : StopReason::Hydrostatic;
      break;
    }
    const Vec3 diff = twice - whole;
    const double error = std::sqrt(dot(diff, diff)) / 15.0;  // Richardson estimate for RK4
    if (error > settings.tolerance && h > settings.min_step) { h *= 0.5; continue; }
    const Vec3 step = twice - p;
    length += std::sqrt(dot(step, step));
    p = twice;
    Vec3 next_d;
    if (f.at(p, d, next_d) != Probe::Ok) { stop = StopReason::Singular; break; }
    d = next_d;
    points.push_back(point_at(field, p, d));
    if (error < settings.tolerance / 32) h = std::min(2 * h, settings.max_step);
  }
  if (stop == StopReason::Bounds) {
    const auto& g = field.grid_sampler();
    viz::GridSampler::Cell cell;
    if (g.locate(p, cell) && g.rock_fraction(cell) < 1.0) stop = StopReason::Opening;
  }
  if (reason) *reason = stop;
  return points;
}

}  // namespace adit::trajectory_ribbons
