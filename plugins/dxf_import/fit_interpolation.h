// SPLINE entities given by fit points only (no control points): the
// B-spline of the spline's degree through every fit point, by global
// interpolation (Piegl & Tiller, The NURBS Book, sections 9.2.1 and 9.2.2):
// chord-length parameters, knots averaged from them, and a sparse linear
// system for the control points. End tangents, when the drawing gives them
// (group codes 12/22/32 and 13/23/33), fix the curve's direction at its
// ends; the derivative's length is the fit points' total chord length, as
// the chord-length parameters make the curve run at about that speed. It
// meets every fit point; between them it may differ a little from the CAD
// program's curve, whose end conditions are its own.
#pragma once

#include "nurbs.h"

#include <string>
#include <vector>

namespace adit::dxf {

constexpr int kMaxFitDegree = 10;

// Why the points cannot be interpolated ("fewer than 2 fit points", ...), or "".
std::string fit_problem(const std::vector<Vec3>& fit, int degree);

// The interpolating curve; its degree is min(degree, control points - 1).
// A zero (or non-finite) tangent is no tangent; tangents need degree 2 or
// more and are otherwise left out.
NurbsCurve interpolate_fit_points(const std::vector<Vec3>& fit, int degree, Vec3 start_tangent = {},
                                  Vec3 end_tangent = {});

}  // namespace adit::dxf
