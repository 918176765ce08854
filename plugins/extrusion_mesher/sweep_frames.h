// Frames for sweeping a contour along a path without in-plane twist.
//
// At each path station the frame is (side, up, tangent), right-handed
// (side x up = tangent). The tangent is the average of the unit directions
// of the two adjoining segments. "Up" is world up (+z) projected onto the
// plane normal to the tangent, so a tunnel floor stays level across the
// path; where the path is within about 11 degrees of vertical that
// projection is ill-defined, and the previous frame is carried over by the
// rotation taking the previous tangent to the new one (rotation-minimizing),
// seeded with world north (+y) if the path starts vertical.
#pragma once

#include <adit/geometry.h>

#include <vector>

namespace adit::meshing {

struct Frame {
  Vec3 side, up, tangent;
  // Scale applied to contour offsets along `bend` so a mitred section keeps
  // the tunnel's width through a bend: 1 / cos(half the turn angle).
  Vec3 bend;
  double bend_stretch = 1.0;
};

// Frame of a plane with the given unit normal (the normal is the tangent).
Frame plane_frame(Vec3 normal);

// One frame per station; throws adit::Error naming the station where the
// path folds back on itself.
std::vector<Frame> sweep_frames(const std::vector<Vec3>& stations);

// The frame's placement of contour offset (a along side, b along up).
Vec3 place(const Frame& frame, double a, double b);

}  // namespace adit::meshing
