// Making a face's boundary polylines conform to the parts already built.
//
// A user draws a face boundary along a tunnel's end, a cavern wall's edge
// or a section; the parts beside it were resampled by their meshers. For a
// conforming weld the face must use exactly their nodes: each stretch of
// the polyline that runs along open edges of the built surface (within
// `tolerance`) is replaced by those edges' nodes, and the stretches along
// nothing built are split to about `element_size` (the same rule on both
// sides of a later shared edge, since that face then snaps to this one).
#pragma once

#include <adit/geometry.h>

namespace adit::core {

// Keeps the polyline's name, layer and direction. `built` may be empty.
Polyline conform_boundary(const Polyline& boundary, const TriangleSurface& built, double tolerance,
                          double element_size);

}  // namespace adit::core
