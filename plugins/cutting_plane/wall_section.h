// Where a cutting plane meets the excavation walls, exactly: a plane cuts
// each flat wall triangle in a straight segment, so the section of a
// triangulated wall is a set of segments with no chord error. They are
// given in the plane's own coordinates, clipped to the plane's part in the
// grid's box, for the conforming triangulation (exact_section.h).
#pragma once

#include "plane_section.h"

#include <adit/geometry.h>

#include <array>
#include <vector>

namespace adit::cutting_plane {

// A point of the plane is origin + a * u + b * v.
struct PlaneFrame {
  Vec3 origin, u, v, normal;
  Vec3 point(double a, double b) const { return origin + a * u + b * v; }
  std::array<double, 2> coordinates(const Vec3& p) const {
    return {dot(p - origin, u), dot(p - origin, v)};
  }
};
PlaneFrame plane_frame(const Plane& plane);

using Point2 = std::array<double, 2>;
struct Segment2 {
  Point2 a, b;
};

// The plane inside the box [lo, hi] as a convex polygon, counter-clockwise
// in (a, b); empty when the plane misses the box.
std::vector<Point2> box_section(const PlaneFrame& frame, Vec3 lo, Vec3 hi);

// Every wall triangle's cut by the plane, clipped to the convex polygon.
// A vertex on the plane counts as above it, so a cut through a vertex is
// made once and neighbouring triangles share their end points exactly
// (each edge's crossing is computed from its end points in one order).
// Triangles lying in the plane give nothing.
std::vector<Segment2> wall_section(const PlaneFrame& frame,
                                   const std::vector<TriangleSurface>& walls,
                                   const std::vector<Point2>& polygon);

}  // namespace adit::cutting_plane
