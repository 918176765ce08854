#include "sweep_frames.h"

#include <adit/error.h>
#include <adit/meshing/polyline_tools.h>

#include <cmath>
#include <string>

namespace adit::meshing {

namespace {

const Vec3 kWorldUp{0, 0, 1};
const Vec3 kWorldNorth{0, 1, 0};
// |up projected| below this (tangent within ~11.5 deg of vertical) counts as
// vertical: the projection would swing wildly with tiny tangent changes.
constexpr double kVerticalLimit = 0.2;

Vec3 project_off(Vec3 v, Vec3 axis) { return v - dot(v, axis) * axis; }

// Rotates v by the smallest rotation taking unit `from` to unit `to`.
Vec3 transport(Vec3 v, Vec3 from, Vec3 to) {
  const Vec3 axis = cross(from, to);
  const double s = norm(axis), c = dot(from, to);
  if (s < 1e-14) return v;
  const Vec3 k = (1.0 / s) * axis;
  // Rodrigues' rotation formula.
  return c * v + s * cross(k, v) + (1 - c) * dot(k, v) * k;
}

Frame complete(Vec3 up, Vec3 tangent) {
  Frame f;
  f.tangent = tangent;
  f.up = unit(project_off(up, tangent), "sweep frame");
  f.side = cross(f.up, f.tangent);
  return f;
}

}  // namespace

Frame plane_frame(Vec3 normal) {
  const Vec3 up = project_off(kWorldUp, normal);
  return complete(norm(up) > kVerticalLimit ? kWorldUp : kWorldNorth, normal);
}

std::vector<Frame> sweep_frames(const std::vector<Vec3>& stations) {
  const std::size_t n = stations.size();
  if (n < 2) throw Error("extrusion path: needs at least two distinct points");
  std::vector<Vec3> dirs(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dirs[i] = unit(stations[i + 1] - stations[i], "extrusion path segment " + std::to_string(i + 1));
  }
  std::vector<Frame> frames(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 before = dirs[i == 0 ? 0 : i - 1], after = dirs[i + 1 == n ? n - 2 : i];
    const Vec3 sum = before + after;
    if (norm(sum) < 1e-9) {
      throw Error("extrusion path folds back on itself at point " + std::to_string(i + 1));
    }
    const Vec3 tangent = unit(sum, "extrusion path tangent");
    const Vec3 up = project_off(kWorldUp, tangent);
    if (norm(up) > kVerticalLimit) {
      frames[i] = complete(kWorldUp, tangent);
    } else if (i == 0) {
      frames[i] = complete(kWorldNorth, tangent);
    } else {
      frames[i] = complete(transport(frames[i - 1].up, frames[i - 1].tangent, tangent), tangent);
    }
    const Vec3 bend = project_off(after - before, tangent);
    const double cos_half = dot(after, tangent);
    if (norm(bend) > 1e-12 && cos_half > 1e-3) {
      frames[i].bend = (1.0 / norm(bend)) * bend;
      frames[i].bend_stretch = 1.0 / cos_half;
    }
  }
  return frames;
}

Vec3 place(const Frame& frame, double a, double b) {
  Vec3 q = a * frame.side + b * frame.up;
  if (frame.bend_stretch != 1.0) q = q + ((frame.bend_stretch - 1.0) * dot(q, frame.bend)) * frame.bend;
  return q;
}

}  // namespace adit::meshing
