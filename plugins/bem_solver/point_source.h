// A point source of the Somigliana identities: what an element adds far
// away (its one-point rule, add_far()), written so that sources can be
// summed: the traction t (area times traction), the double-layer moment
// M = u n^T (area times displacement, outer product with the normal) and
// the area vector a = area n for the winding number. All three enter the
// field linearly, so a cluster of sources can be replaced by a few with
// summed strengths (Chebyshev anterpolation, fast_field.cpp).
#pragma once

#include "field_evaluator.h"

namespace adit::bem {

struct PointSource {
  Vec3 position;
  double strength[15] = {};  // t (3), M row-major (9), a (3)

  void add_scaled(const PointSource& s, double w) {
    for (int k = 0; k < 15; ++k) strength[k] += w * s.strength[k];
  }
};

inline PointSource point_source(const FarElement& f) {
  PointSource s;
  s.position = f.centroid;
  const double t[3] = {f.area_traction.x, f.area_traction.y, f.area_traction.z};
  const double u[3] = {f.area_displacement.x, f.area_displacement.y, f.area_displacement.z};
  const double n[3] = {f.normal.x, f.normal.y, f.normal.z};
  for (int k = 0; k < 3; ++k) {
    s.strength[k] = t[k];
    for (int l = 0; l < 3; ++l) s.strength[3 + 3 * k + l] = u[k] * n[l];
    s.strength[12 + k] = f.area * n[k];
  }
  return s;
}

// add_far() for a general source at position y: with M = u n^T,
// q u = M d, q (d.u) = d^T M d, n.u = tr M, (d.u) n = M^T d.
inline void add_point_source(const ElasticConstants& c, const double* s, Vec3 y, Vec3 x,
                             RawEvaluation& out) {
  const Vec3 r = y - x;
  const double r2 = dot(r, r), inv_r = 1.0 / std::sqrt(r2);
  const double D[3] = {r.x * inv_r, r.y * inv_r, r.z * inv_r};
  const double* T = s;
  const double* M = s + 3;
  const double* A = s + 12;
  const double nu = c.nu, b = 1.0 - 2.0 * nu;
  const double Md[3] = {M[0] * D[0] + M[1] * D[1] + M[2] * D[2],
                        M[3] * D[0] + M[4] * D[1] + M[5] * D[2],
                        M[6] * D[0] + M[7] * D[1] + M[8] * D[2]};
  const double Mtd[3] = {M[0] * D[0] + M[3] * D[1] + M[6] * D[2],
                         M[1] * D[0] + M[4] * D[1] + M[7] * D[2],
                         M[2] * D[0] + M[5] * D[1] + M[8] * D[2]};
  const double dMd = D[0] * Md[0] + D[1] * Md[1] + D[2] * Md[2];
  const double trM = M[0] + M[4] + M[8];
  const double dt = D[0] * T[0] + D[1] * T[1] + D[2] * T[2];
  const double fu = c.cu * inv_r, ft = c.ct * inv_r * inv_r;
  double u_out[3];
  for (int i = 0; i < 3; ++i)
    u_out[i] = fu * ((3.0 - 4.0 * nu) * T[i] + dt * D[i]) -
               ft * (b * Md[i] + 3.0 * dMd * D[i] - b * (trM * D[i] - Mtd[i]));
  out.displacement = out.displacement + Vec3{u_out[0], u_out[1], u_out[2]};
  const double fd = c.cd * inv_r * inv_r, fs = c.cs * inv_r * inv_r * inv_r;
  static const int I[6] = {0, 1, 2, 0, 1, 2}, J[6] = {0, 1, 2, 1, 2, 0};
  for (int q = 0; q < 6; ++q) {
    const int i = I[q], j = J[q];
    const double delta = i == j ? 1.0 : 0.0, dd = D[i] * D[j];
    const double single = b * (T[i] * D[j] + T[j] * D[i] - delta * dt) + 3.0 * dd * dt;
    const double dbl =
        3.0 * (b * delta * dMd + nu * (Md[i] * D[j] + Md[j] * D[i]) - 5.0 * dd * dMd) +
        3.0 * nu * (Mtd[i] * D[j] + Mtd[j] * D[i]) +
        b * (3.0 * trM * dd + M[3 * i + j] + M[3 * j + i]) - (1.0 - 4.0 * nu) * trM * delta;
    out.stress[q] += fd * single - fs * dbl;
  }
  out.winding -=
      (D[0] * A[0] + D[1] * A[1] + D[2] * A[2]) * inv_r * inv_r / (4.0 * 3.14159265358979323846);
}

}  // namespace adit::bem
