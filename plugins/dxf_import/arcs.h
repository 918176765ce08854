// Arcs as polyline points within a chord tolerance: the largest distance
// between the arc and its chords is at most `tolerance` (sagitta
// r (1 - cos(step / 2)) <= tolerance), unless `max_segments` caps the count.
#pragma once

#include <adit/geometry.h>

#include <vector>

namespace adit::dxf {

struct ArcSampling {
  double tolerance = 0.01;  // drawing units
  int max_segments = 1024;  // per arc; bounds memory on absurd input
};

// Segments for sweep `sweep_rad` of radius r, at least `minimum`.
int arc_segments(double radius, double sweep_rad, const ArcSampling& sampling, int minimum);

// The points strictly between p0 and p1 of the arc of a polyline segment
// with bulge b = tan(included angle / 4), b > 0 counter-clockwise, in the x-y
// plane (z interpolated linearly).
std::vector<Vec3> bulge_points(Vec3 p0, Vec3 p1, double bulge, const ArcSampling& sampling);

// ARC (both ends included) or CIRCLE (full: n points, not repeating the
// first) in the x-y plane at the centre's z; angles in degrees,
// counter-clockwise from start to end.
std::vector<Vec3> arc_points(Vec3 centre, double radius, double start_deg, double end_deg,
                             bool full, const ArcSampling& sampling);

}  // namespace adit::dxf
