// ELLIPSE entities as polyline points within a chord tolerance. DXF gives
// the centre and the major-axis end (relative to the centre) in world
// coordinates, the minor-to-major ratio, start and end parameters (radians)
// and the extrusion direction N: points are
//   centre + major cos t + ratio (N x major) sin t,
// so t runs counter-clockwise seen from the tip of N.
#pragma once

#include "arcs.h"

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::dxf {

struct EllipseGeometry {
  Vec3 centre;
  Vec3 major;               // centre to the major-axis end
  double ratio = 1;         // minor / major, in (0, 1]
  double start = 0, end = 0;  // parameters, radians
  bool full = false;        // a closed ellipse (end - start a whole turn)
  Vec3 normal{0, 0, 1};     // extrusion direction, any length but zero
};

// Why the geometry cannot be drawn ("major axis is zero", ...), or "".
std::string ellipse_problem(const EllipseGeometry& e);

// Full: n points, not repeating the first; partial: both ends included. The
// parameter step h keeps every chord within the tolerance: a chord of a C2
// curve departs from it by at most h^2 / 8 max|c''| and |c''(t)| <= |major|.
std::vector<Vec3> ellipse_points(const EllipseGeometry& e, const ArcSampling& sampling);

// Parameter sweep from start to end, in (0, 2 pi] (a whole turn when full).
double ellipse_sweep(const EllipseGeometry& e);

}  // namespace adit::dxf
