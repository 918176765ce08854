// A cutting plane that follows the walls exactly: the plane's part in the
// grid's box, less the openings, triangulated conforming to the plane-wall
// section (wall_section.h) with CGAL's constrained Delaunay mesher, valued
// at its own vertices by the caller (the solver's solution), and refined
// where the values are not yet linear across a triangle, which is near the
// walls, where the stress concentrates.
#pragma once

#include "plane_section.h"

#include <adit/geometry.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace adit::cutting_plane {

// The value at each point (NaN where there is none, e.g. inside an opening).
using PointValues = std::function<std::vector<double>(const std::vector<Vec3>&)>;

struct ExactSectionOptions {
  double max_edge = 1.0;  // m: the starting triangles' largest edge
  double tolerance =
      0.02;  // of the plane's value range: the largest change a refinement may still make
  double min_edge = 0.02;  // m: edges no shorter are not split
  double near_wall = 2.0;  // m: only edges with an end this close to a wall are tested (the grid's
                           // step is enough further out)
  int max_rounds = 8;      // refinement rounds at most
  std::size_t max_points = 400'000;  // triangulation vertices at most
};

struct ExactSectionStats {
  std::size_t wall_segments = 0;  // plane-wall section segments (after clipping to the box)
  std::size_t evaluated = 0;      // points given to `values`
  std::size_t refined = 0;        // vertices added by value refinement
  int rounds = 0;                 // refinement rounds that added vertices
  double largest_change = 0;      // of the last round's tested midpoints, in value units
};

// The plane's rock part in the box [lo, hi] into `out` (every vertex with
// its value); points on the walls are rock. Throws adit::Error when a wall
// is not a closed surface (then inside and outside are not defined).
ExactSectionStats cut_exact(const std::vector<TriangleSurface>& walls, const Plane& plane, Vec3 lo,
                            Vec3 hi, const PointValues& values, const ExactSectionOptions& options,
                            Section& out);

}  // namespace adit::cutting_plane
