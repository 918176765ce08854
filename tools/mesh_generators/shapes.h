// Exact closed surfaces, outward-oriented (counter-clockwise seen from
// outside, i.e. from the rock around an opening).
#pragma once

#include <adit/geometry.h>

namespace adit::tools {

// Icosahedron refined `level` times by edge midpoints pushed to the sphere.
TriangleSurface icosphere(int level, double radius);
// Axis along z from z = 0 to `length`; `segments` around; caps fanned from
// their centre node; rings spaced close to the segment length.
TriangleSurface closed_cylinder(double radius, double length, int segments);
// [0,sx] x [0,sy] x [0,sz], each face a grid of squares of side `cell`
// split into two triangles; sizes must be multiples of cell.
TriangleSurface box(double sx, double sy, double sz, double cell);

}  // namespace adit::tools
