// Chooses and applies the quadrature for one element seen from a source
// point: a Duffy map when the source is a vertex of the element, adaptive
// subdivision when it is close, and fixed rules graded by distance else.
// The callback receives (N[3] at the point, point y, weight in m^2).
#pragma once

#include "triangle_quadrature.h"
#include "vector_math.h"

#include <array>
#include <vector>

namespace adit::bem {

struct QuadratureSettings {
  int singular_points = 6;           // Gauss points per direction of the Duffy map
  double near_ratio = 2.0;           // distance / element size below which to subdivide
  double mid_ratio = 4.0;            // below: 7-point rule; above: 3-point
  double far_ratio = 10.0;           // above: 1-point rule
  int max_depth = 12;                // subdivision levels at most
  std::vector<TrianglePoint> duffy;  // built from singular_points
};

QuadratureSettings make_quadrature_settings(int singular_points, double near_ratio,
                                            double mid_ratio, double far_ratio);

using Bary = std::array<double, 3>;

namespace detail {

template <class F>
void apply_rule(const std::vector<TrianglePoint>& rule, const Vec3 (&p)[3], const Bary (&c)[3],
                double area, F& f) {
  for (const TrianglePoint& q : rule) {
    const Bary N = {q.bary[0] * c[0][0] + q.bary[1] * c[1][0] + q.bary[2] * c[2][0],
                    q.bary[0] * c[0][1] + q.bary[1] * c[1][1] + q.bary[2] * c[2][1],
                    q.bary[0] * c[0][2] + q.bary[1] * c[1][2] + q.bary[2] * c[2][2]};
    const Vec3 y = N[0] * p[0] + N[1] * p[1] + N[2] * p[2];
    f(N, y, q.weight * area);
  }
}

inline constexpr Bary kWholeTriangle[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// Distance from x to the centroid of the sub-triangle with corners c[k]
// (barycentric in the element p), in sizes.
inline double graded_ratio(Vec3 x, const Vec3 (&p)[3], const Bary (&c)[3], double size) {
  Vec3 corner[3];
  for (int k = 0; k < 3; ++k) corner[k] = c[k][0] * p[0] + c[k][1] * p[1] + c[k][2] * p[2];
  const Vec3 centroid = (1.0 / 3.0) * (corner[0] + corner[1] + corner[2]);
  return norm(centroid - x) / size;
}

// The fixed rule for a sub-triangle at that ratio and depth, or nullptr
// when it is subdivided.
inline const std::vector<TrianglePoint>* graded_rule(const QuadratureSettings& s, double ratio,
                                                     int depth) {
  if (ratio >= s.far_ratio) return &triangle_rule_1();
  if (ratio >= s.mid_ratio) return &triangle_rule_3();
  if (ratio >= s.near_ratio || depth >= s.max_depth) return &triangle_rule_7();
  return nullptr;
}

// Sub-triangle with corners c[k] (barycentric in the parent element).
template <class F>
void integrate_graded(const QuadratureSettings& s, Vec3 x, const Vec3 (&p)[3], const Bary (&c)[3],
                      double area, double size, int depth, F& f) {
  const double ratio = graded_ratio(x, p, c, size);
  if (const std::vector<TrianglePoint>* rule = graded_rule(s, ratio, depth))
    return apply_rule(*rule, p, c, area, f);
  Bary m[3];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) m[k][l] = 0.5 * (c[k][l] + c[(k + 1) % 3][l]);
  const Bary children[4][3] = {
      {c[0], m[0], m[2]}, {m[0], c[1], m[1]}, {m[2], m[1], c[2]}, {m[0], m[1], m[2]}};
  for (const auto& child : children)
    integrate_graded(s, x, p, child, 0.25 * area, 0.5 * size, depth + 1, f);
}

}  // namespace detail

// Regular or near-singular: x is not a vertex of the element.
template <class F>
void integrate_element(const QuadratureSettings& s, Vec3 x, const Vec3 (&p)[3], double area,
                       double size, F&& f) {
  detail::integrate_graded(s, x, p, detail::kWholeTriangle, area, size, 0, f);
}

// Weakly singular: x is vertex `singular` of the element.
template <class F>
void integrate_element_singular(const QuadratureSettings& s, int singular, const Vec3 (&p)[3],
                                double area, F&& f) {
  const int k0 = singular, k1 = (singular + 1) % 3, k2 = (singular + 2) % 3;
  for (const TrianglePoint& q : s.duffy) {
    Bary N;
    N[k0] = q.bary[0];
    N[k1] = q.bary[1];
    N[k2] = q.bary[2];
    const Vec3 y = N[0] * p[0] + N[1] * p[1] + N[2] * p[2];
    f(N, y, q.weight * area);
  }
}

}  // namespace adit::bem
