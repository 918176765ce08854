// The plane new vertices are drawn on: a plan at an elevation, a vertical
// section along north-south or east-west through a point, or any plane by
// a point and a normal. A point of the plane has 2D coordinates (s, t)
// along its axes u and v; the grid that clicks snap to is laid out in those
// coordinates from the plane's origin, which for the presets is the model
// origin projected onto the plane, so grid lines fall on round model
// coordinates (mine grids) however far the drawing is from the origin.
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace adit::core {

struct WorkPlane {
  std::string name;  // "plan at 120 m", for the user
  Vec3 origin;       // model coordinates
  Vec3 u{1, 0, 0};   // unit, in the plane
  Vec3 v{0, 1, 0};   // unit, in the plane, square to u

  Vec3 normal() const { return cross(u, v); }
  Vec3 point(double s, double t) const { return origin + s * u + t * v; }
  std::array<double, 2> coordinates(Vec3 p) const;  // of p's projection
  Vec3 project(Vec3 p) const;                        // nearest point of the plane
};

// Horizontal, `elevation` m up the model's vertical axis; u east, v north.
WorkPlane plan_plane(const Axes& axes, double elevation);
// Vertical, through `through`, containing north: u north, v up.
WorkPlane north_south_section(const Axes& axes, Vec3 through);
// Vertical, through `through`, containing east: u east, v up.
WorkPlane east_west_section(const Axes& axes, Vec3 through);
// Through `point` square to `normal`; u horizontal where the plane is not,
// v = normal x u. Throws adit::Error for a zero or non-finite normal.
WorkPlane plane_through(const Axes& axes, Vec3 point, Vec3 normal);

// The plane a polyline's points lie in, through `through`: a plan or a
// north-south or east-west section when it is one (so the grid stays on
// round coordinates), else by point and normal. nullopt when the points are
// collinear or not coplanar within 1e-6 of their extent. A dragged vertex
// moves in its own polyline's plane, whatever plane is set for drawing.
std::optional<WorkPlane> polyline_plane(const Axes& axes, const std::vector<Vec3>& points, Vec3 through);

// Where the ray eye + k direction (k > 0) meets the plane; nullopt when the
// ray runs parallel to it or the plane is behind the eye.
std::optional<Vec3> intersect(const WorkPlane& plane, Vec3 eye, Vec3 direction);

// The grid node nearest p's projection, nodes `spacing` apart in (s, t);
// spacing <= 0 means no grid (the projection itself).
Vec3 snap_to_grid(const WorkPlane& plane, Vec3 p, double spacing);

struct GridLine {
  Vec3 a, b;
  bool major = false;  // every tenth line, for drawing
};
// The grid lines within a square of half-width `half_extent` (in the plane)
// about `centre`'s projection. At most max_lines per direction: beyond
// that the square shrinks about the centre, so a fine grid in a wide view
// cannot make millions of lines.
std::vector<GridLine> grid_lines(const WorkPlane& plane, Vec3 centre, double half_extent, double spacing,
                                 int max_lines = 201);

}  // namespace adit::core
