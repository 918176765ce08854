// Quadrature on the reference triangle, in barycentric coordinates
// (N0, N1, N2) with weights summing to 1 (multiply by the area).
//   fixed rules   1, 3 and 7 points (degree 1, 2, 5) for regular integrals
//   Gauss-Legendre on [0, 1] for the Duffy map at a singular vertex
#pragma once

#include <array>
#include <vector>

namespace adit::bem {

struct TrianglePoint {
  std::array<double, 3> bary;
  double weight;
};

const std::vector<TrianglePoint>& triangle_rule_1();
const std::vector<TrianglePoint>& triangle_rule_3();
const std::vector<TrianglePoint>& triangle_rule_7();

struct LinePoint {
  double x;  // in [0, 1]
  double weight;
};

// n-point Gauss-Legendre rule on [0, 1], exact to degree 2n - 1.
std::vector<LinePoint> gauss_legendre_01(int n);

// Duffy map with the singular point at vertex 0: the unit square (u, v) goes
// to N = (1 - u, u (1 - v), u v); the Jacobian factor u (times 2 x area) is
// folded into the weights, which then sum to 1 like the other rules.
std::vector<TrianglePoint> duffy_rule(int points_per_direction);

}  // namespace adit::bem
