// The open boundary of a built surface as closed loops of its own nodes:
// what a recipe's {"boundary_of": PART} input hands to the facer, so an
// end face uses exactly the nodes of the part it closes.
#pragma once

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::core {

// Each loop of open edges (edges of one triangle), its points running the
// way the triangles run those edges, in a deterministic order (by the
// first open edge met). Throws adit::Error naming `what` when the open
// edges do not chain into closed loops (an inconsistently oriented surface).
std::vector<Polyline> open_boundary_loops(const TriangleSurface& surface, const std::string& what);

// The mean of the points (a loop's or a contour's centre).
Vec3 centroid(const Polyline& line);

}  // namespace adit::core
