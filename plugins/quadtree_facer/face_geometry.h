// The plane of a face and its boundary loops in 2D plane coordinates.
//
// A face's boundaries are closed polylines in one plane. Each belongs to a
// side (0 or 1): for an intersection face, side 0 bounds the ends of the
// parts on one side of the plane and side 1 those on the other (thesis
// Fig. 3.11). A point is in the face region when it is inside (odd-parity
// rule) the side-0 loops or the side-1 loops, but not both.
#pragma once

#include <adit/geometry.h>

#include <vector>

namespace adit::facer {

struct Point2 {
  double x = 0, y = 0;
};

struct Loop2 {
  std::vector<Point2> points;  // closed: last joins first
  int side = 0;
  std::vector<std::uint32_t> node_ids;  // output node of each point
};

// An orthonormal frame with origin in the face plane: axis_u x axis_v = normal.
struct FacePlane {
  Vec3 origin, axis_u, axis_v, normal;
  Point2 to_plane(Vec3 p) const;
  Vec3 to_space(Point2 p) const;
};

// Frame with the given unit normal and origin.
FacePlane make_plane(Vec3 origin, Vec3 unit_normal);

// 0: outside the face region; 1: inside side 0 only; 2: inside side 1 only.
int region_code(const std::vector<Loop2>& loops, Point2 p);

// Distance from p to the nearest boundary segment; that segment's length
// goes to *segment_length when given.
double distance_to_boundary(const std::vector<Loop2>& loops, Point2 p, double* segment_length = nullptr);

// Twice the signed area of triangle abc (positive counter-clockwise).
double orient(Point2 a, Point2 b, Point2 c);

}  // namespace adit::facer
