// SPLINE entities given by fit points only (no control points): the
// B-spline of the spline's degree through every fit point, by global
// interpolation (Piegl & Tiller, The NURBS Book, section 9.2.1): chord-length
// parameters, knots averaged from them, and a banded linear system for the
// control points. It meets every fit point; between them it may differ a
// little from the CAD program's curve, whose end conditions are its own.
#pragma once

#include "nurbs.h"

#include <string>
#include <vector>

namespace adit::dxf {

constexpr int kMaxFitDegree = 10;

// Why the points cannot be interpolated ("fewer than 2 fit points", ...), or "".
std::string fit_problem(const std::vector<Vec3>& fit, int degree);

// The interpolating curve; its degree is min(degree, fit points - 1).
NurbsCurve interpolate_fit_points(const std::vector<Vec3>& fit, int degree);

}  // namespace adit::dxf
