// SPLINE entities: B-spline and NURBS curves evaluated by de Boor's
// algorithm (on homogeneous coordinates, so rational curves such as exact
// circle arcs come out exact) and sampled into polyline points within a
// chord tolerance.
//   degree p, control points P_0..P_{n-1} with weights w_i > 0, knots
//   t_0 <= ... <= t_{n+p} (n + p + 1 of them); the curve runs over
//   [t_p, t_n].
#pragma once

#include "arcs.h"

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::dxf {

struct NurbsCurve {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec3> control;
  std::vector<double> weights;  // one per control point, or empty for all 1
};

constexpr int kMaxSplineDegree = 25;

// Why the curve cannot be evaluated ("knots decrease at knot 4", ...), or "".
std::string nurbs_problem(const NurbsCurve& curve);

// The point at parameter u, clamped to [t_p, t_n]. The curve must be valid.
Vec3 nurbs_point(const NurbsCurve& curve, double u);

// Points from t_p to t_n, both ends included. Each knot span is split until
// the curve at a quarter, half and three quarters of every piece lies within
// the tolerance of its chord (at most sampling.max_segments pieces a span).
// Throws adit::Error when the curve would need more than max_points points.
std::vector<Vec3> nurbs_points(const NurbsCurve& curve, const ArcSampling& sampling,
                               std::size_t max_points);

}  // namespace adit::dxf
