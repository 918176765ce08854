#include "analytic_solutions.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace adit::bem::test {

ElasticField sphere_uniaxial_z(double a, double T, double E, double nu, Vec3 x) {
  const double mu = E / (2.0 * (1.0 + nu));
  const double R2 = dot(x, x), R = std::sqrt(R2), r = std::hypot(x.x, x.y), z = x.z;
  const double k = T / (14.0 - 10.0 * nu), alpha = a * a / R2, a3 = a * a * a / (R2 * R);
  const double q = r * r / R2;  // r^2 / R^2
  const double s_rr = k * a3 * (9 - 15 * nu - 12 * alpha - q * (72 - 15 * nu - 105 * alpha) + 15 * q * q * (5 - 7 * alpha));
  const double s_tt = k * a3 * (9 - 15 * nu - 12 * alpha - 15 * q * (1 - 2 * nu - alpha));
  const double s_zz =
      T * (1 - a3 / (14 - 10 * nu) * (38 - 10 * nu - 24 * alpha - q * (117 - 15 * nu - 120 * alpha) + 15 * q * q * (5 - 7 * alpha)));
  const double s_zr = k * (a * a * a * z * r / (R2 * R2 * R)) * (-3 * (19 - 5 * nu) + 60 * alpha + 15 * q * (5 - 7 * alpha));
  // Cylindrical (r, theta, z) to Cartesian.
  const double c = r > 0 ? x.x / r : 1.0, s = r > 0 ? x.y / r : 0.0;
  ElasticField f;
  f.stress = {s_rr * c * c + s_tt * s * s, s_rr * s * s + s_tt * c * c, s_zz, (s_rr - s_tt) * c * s, s_zr * s, s_zr * c};
  // Goodier's displacement (perturbation), theta measured from z.
  const double A = -(T * a * a * a / (8 * mu)) * (13 - 10 * nu) / (7 - 5 * nu);
  const double B = (T * std::pow(a, 5) / (8 * mu)) / (7 - 5 * nu);
  const double C = (T * a * a * a / (8 * mu)) * 5 * (1 - 2 * nu) / (7 - 5 * nu);
  const double cos_t = z / R, sin_t = r / R;
  const double cos2 = cos_t * cos_t - sin_t * sin_t, sin2 = 2 * sin_t * cos_t;
  const double uR = -A / R2 - 3 * B / (R2 * R2) + ((5 - 4 * nu) / (1 - 2 * nu) * C / R2 - 9 * B / (R2 * R2)) * cos2;
  const double uT = -(2 * C / R2 + 6 * B / (R2 * R2)) * sin2;
  // e_R = (sin t c, sin t s, cos t), e_theta = (cos t c, cos t s, -sin t).
  f.displacement = {uR * sin_t * c + uT * cos_t * c, uR * sin_t * s + uT * cos_t * s, uR * cos_t - uT * sin_t};
  return f;
}

ElasticField sphere_general(double a, const Sym& far, double E, double nu, Vec3 x) {
  Eigen::Matrix3d m;
  m << far[0], far[3], far[5], far[3], far[1], far[4], far[5], far[4], far[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  ElasticField total{{0, 0, 0, 0, 0, 0}, {}};
  for (int p = 0; p < 3; ++p) {
    // Frame with its z axis along principal direction p.
    const Eigen::Vector3d ez = eig.eigenvectors().col(p);
    const Eigen::Vector3d helper = std::fabs(ez.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d ex = helper.cross(ez).normalized(), ey = ez.cross(ex);
    Eigen::Matrix3d Q;  // rows: local axes in global coordinates
    Q.row(0) = ex;
    Q.row(1) = ey;
    Q.row(2) = ez;
    const Eigen::Vector3d xl = Q * Eigen::Vector3d(x.x, x.y, x.z);
    const ElasticField fl = sphere_uniaxial_z(a, eig.eigenvalues()(p), E, nu, {xl.x(), xl.y(), xl.z()});
    Eigen::Matrix3d sl;
    sl << fl.stress[0], fl.stress[3], fl.stress[5], fl.stress[3], fl.stress[1], fl.stress[4], fl.stress[5],
        fl.stress[4], fl.stress[2];
    const Eigen::Matrix3d sg = Q.transpose() * sl * Q;
    const Eigen::Vector3d ug = Q.transpose() * Eigen::Vector3d(fl.displacement.x, fl.displacement.y, fl.displacement.z);
    const Sym s = {sg(0, 0), sg(1, 1), sg(2, 2), sg(0, 1), sg(1, 2), sg(2, 0)};
    for (int c = 0; c < 6; ++c) total.stress[c] += s[c];
    total.displacement = total.displacement + Vec3{ug.x(), ug.y(), ug.z()};
  }
  return total;
}

Sym kirsch_x(double a, double S, double szz_inf, double nu, Vec3 x) {
  const double r2 = x.x * x.x + x.y * x.y, r = std::sqrt(r2);
  const double c = x.x / r, s = x.y / r, cos2 = c * c - s * s, sin2 = 2 * s * c;
  const double q = a * a / r2;
  const double s_rr = S / 2 * (1 - q) + S / 2 * (1 - 4 * q + 3 * q * q) * cos2;
  const double s_tt = S / 2 * (1 + q) - S / 2 * (1 + 3 * q * q) * cos2;
  const double s_rt = -S / 2 * (1 + 2 * q - 3 * q * q) * sin2;
  const double s_zz = szz_inf - 2 * nu * S * q * cos2;
  return {s_rr * c * c + s_tt * s * s - 2 * s_rt * s * c, s_rr * s * s + s_tt * c * c + 2 * s_rt * s * c, s_zz,
          (s_rr - s_tt) * s * c + s_rt * (c * c - s * s), 0, 0};
}

}  // namespace adit::bem::test
