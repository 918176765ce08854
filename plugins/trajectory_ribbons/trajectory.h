// Integration of one stress trajectory: the curve everywhere tangent to the
// major principal direction, by 4th-order Runge-Kutta with step-doubling
// error control (Press et al.), direction sign kept from step to step.
#pragma once

#include "tensor_sampler.h"

#include <vector>

namespace adit::trajectory_ribbons {

struct TrajectorySettings {
  double initial_step = 0.5;  // m
  double max_step = 1.0;      // m: about one grid cell, so no cell is skipped
  double min_step = 1e-4;     // m: below this the field is singular; stop
  double tolerance = 1e-3;    // m: allowed position error per step
  double max_length = 100;    // m traced each way from the seed
  double hydrostatic = 0.01;  // stop where sigma1 - sigma2 <= this * max |sigma|
  int max_steps = 20000;      // per direction, a guard against cycles
};

enum class StopReason { Length, Bounds, Opening, Hydrostatic, Singular, Steps };

struct TrajectoryPoint {
  Vec3 position;
  viz::PrincipalStresses principal;  // axes[0] aligned with the direction of travel
};

// Points from the seed (first) onwards, following +direction first (the
// major direction's sign is chosen so dot(direction, e1) >= 0). Empty when
// the seed itself is outside the rock or hydrostatic.
std::vector<TrajectoryPoint> trace(const TensorSampler& field, Vec3 seed, Vec3 direction,
                                   const TrajectorySettings& settings, StopReason* reason = nullptr);

}  // namespace adit::trajectory_ribbons
