// Snapping a click to an existing vertex: the vertex nearest the mouse ray
// in angle, seen from the eye, within a few pixels' worth of angle. So a
// new polyline can start on, end on or close at a vertex exactly, and a
// path can begin on a contour's vertex off the work plane.
#pragma once

#include <adit/geometry.h>

#include <optional>
#include <vector>

namespace adit::core {

// The candidate nearest the ray eye + k direction (k > 0) in the angle
// between the ray and eye -> candidate, when that angle is at most
// max_angle (radians); ties go to the nearer candidate, then the first.
// Candidates behind the eye or non-finite are skipped.
std::optional<Vec3> nearest_vertex_on_ray(const std::vector<Vec3>& candidates, Vec3 eye,
                                          Vec3 direction, double max_angle);

}  // namespace adit::core
