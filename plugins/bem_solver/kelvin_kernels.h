// Kelvin fundamental solutions of 3D isotropic elasticity (tension
// positive). r = y - x points from the source x to the field point y; n is
// the boundary normal at y pointing out of the rock (into the opening).
//   U_ij  displacement kernel        1/(16 pi mu (1-nu) r) [(3-4nu) d_ij + r_i r_j]
//   T_ij  traction kernel            -1/(8 pi (1-nu) r^2) {dr/dn [(1-2nu) d_ij + 3 r_i r_j]
//                                                          - (1-2nu)(r_i n_j - r_j n_i)}
//   D_kij t_k  stress from tractions  (Somigliana stress identity, single layer)
//   S_kij u_k  stress from displacements (double layer)
#pragma once

#include "vector_math.h"

namespace adit::bem {

struct ElasticConstants {
  double E = 1.0, nu = 0.25, mu = 0.4;
  double cu = 0.0, ct = 0.0, cd = 0.0, cs = 0.0;  // kernel prefactors

  ElasticConstants() = default;
  ElasticConstants(double young, double poisson) : E(young), nu(poisson) {
    mu = E / (2.0 * (1.0 + nu));
    const double pi = 3.14159265358979323846;
    cu = 1.0 / (16.0 * pi * mu * (1.0 - nu));
    ct = -1.0 / (8.0 * pi * (1.0 - nu));
    cd = 1.0 / (8.0 * pi * (1.0 - nu));
    cs = mu / (4.0 * pi * (1.0 - nu));
  }
};

// Displacement and traction kernels at one pair of points.
inline void kelvin_ut(const ElasticConstants& c, Vec3 r_vec, Vec3 n, Mat3& U, Mat3& T) {
  const double r2 = dot(r_vec, r_vec);
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double d[3] = {r_vec.x * inv_r, r_vec.y * inv_r, r_vec.z * inv_r};
  const double nn[3] = {n.x, n.y, n.z};
  const double drdn = d[0] * nn[0] + d[1] * nn[1] + d[2] * nn[2];
  const double a = 3.0 - 4.0 * c.nu, b = 1.0 - 2.0 * c.nu;
  const double fu = c.cu * inv_r, ft = c.ct * inv_r * inv_r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double delta = i == j ? 1.0 : 0.0;
      U[3 * i + j] = fu * (a * delta + d[i] * d[j]);
      T[3 * i + j] = ft * (drdn * (b * delta + 3.0 * d[i] * d[j]) - b * (d[i] * nn[j] - d[j] * nn[i]));
    }
}

// The traction kernel alone (the entries of H need no U): the same
// expressions as kelvin_ut(), so both give the same T to the last bit.
inline void kelvin_t(const ElasticConstants& c, Vec3 r_vec, Vec3 n, Mat3& T) {
  const double r2 = dot(r_vec, r_vec);
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double d[3] = {r_vec.x * inv_r, r_vec.y * inv_r, r_vec.z * inv_r};
  const double nn[3] = {n.x, n.y, n.z};
  const double drdn = d[0] * nn[0] + d[1] * nn[1] + d[2] * nn[2];
  const double b = 1.0 - 2.0 * c.nu;
  const double ft = c.ct * inv_r * inv_r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double delta = i == j ? 1.0 : 0.0;
      T[3 * i + j] = ft * (drdn * (b * delta + 3.0 * d[i] * d[j]) - b * (d[i] * nn[j] - d[j] * nn[i]));
    }
}

// The displacement kernel alone (the loads need no T), as in kelvin_ut().
inline void kelvin_u(const ElasticConstants& c, Vec3 r_vec, Mat3& U) {
  const double r2 = dot(r_vec, r_vec);
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double d[3] = {r_vec.x * inv_r, r_vec.y * inv_r, r_vec.z * inv_r};
  const double a = 3.0 - 4.0 * c.nu;
  const double fu = c.cu * inv_r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double delta = i == j ? 1.0 : 0.0;
      U[3 * i + j] = fu * (a * delta + d[i] * d[j]);
    }
}

// Stress at the source x (6 components, tension positive) from a traction t
// and a displacement u at y, both per unit area: sigma += w (D.t - S.u).
inline void somigliana_stress(const ElasticConstants& c, Vec3 r_vec, Vec3 n, Vec3 t, Vec3 u, double w,
                              std::array<double, 6>& sigma) {
  const double r2 = dot(r_vec, r_vec);
  const double inv_r = 1.0 / std::sqrt(r2);
  const Vec3 d = inv_r * r_vec;
  const double nu = c.nu, b = 1.0 - 2.0 * nu;
  const double dt = dot(d, t), du = dot(d, u), nu_dot = dot(n, u), q = dot(d, n);
  const double fd = w * c.cd * inv_r * inv_r;
  const double fs = w * c.cs * inv_r * inv_r * inv_r;
  const double D[3] = {d.x, d.y, d.z}, N[3] = {n.x, n.y, n.z}, Tt[3] = {t.x, t.y, t.z},
               Uu[3] = {u.x, u.y, u.z};
  static const int I[6] = {0, 1, 2, 0, 1, 2}, J[6] = {0, 1, 2, 1, 2, 0};
  for (int s = 0; s < 6; ++s) {
    const int i = I[s], j = J[s];
    const double delta = i == j ? 1.0 : 0.0;
    const double single = b * (Tt[i] * D[j] + Tt[j] * D[i] - delta * dt) + 3.0 * D[i] * D[j] * dt;
    const double dbl = 3.0 * q * (b * delta * du + nu * (Uu[i] * D[j] + Uu[j] * D[i]) - 5.0 * D[i] * D[j] * du) +
                       3.0 * nu * (N[i] * D[j] + N[j] * D[i]) * du +
                       b * (3.0 * nu_dot * D[i] * D[j] + N[j] * Uu[i] + N[i] * Uu[j]) -
                       (1.0 - 4.0 * nu) * nu_dot * delta;
    sigma[s] += fd * single - fs * dbl;
  }
}

// Displacement at the source x from t and u at y: disp += w (U.t - T.u).
inline void somigliana_displacement(const ElasticConstants& c, Vec3 r_vec, Vec3 n, Vec3 t, Vec3 u,
                                    double w, Vec3& disp) {
  Mat3 U, T;
  kelvin_ut(c, r_vec, n, U, T);
  const Vec3 ut = mul(U, t), tu = mul(T, u);
  disp = disp + w * (ut - tu);
}

}  // namespace adit::bem
