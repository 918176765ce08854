#include <adit/viz/principal_stress.h>

#include <algorithm>
#include <cmath>

namespace adit::viz {

std::array<double, 3> principal_values(const SymTensor& t) {
  const double xx = t[0], yy = t[1], zz = t[2], xy = t[3], yz = t[4], zx = t[5];
  const double off = xy * xy + yz * yz + zx * zx;
  const double mean = (xx + yy + zz) / 3.0;
  const double dx = xx - mean, dy = yy - mean, dz = zz - mean;
  const double p2 = dx * dx + dy * dy + dz * dz + 2.0 * off;
  if (p2 <= 1e-300 * (1.0 + mean * mean)) return {mean, mean, mean};
  const double p = std::sqrt(p2 / 6.0);
  // det of the deviator divided by p^3, halved: cos(3 theta).
  const double det = dx * (dy * dz - yz * yz) - xy * (xy * dz - yz * zx) + zx * (xy * yz - dy * zx);
  const double r = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  constexpr double kTwoThirdsPi = 2.0943951023931954923;
  const double s1 = mean + 2.0 * p * std::cos(phi);
  const double s3 = mean + 2.0 * p * std::cos(phi + kTwoThirdsPi);
  const double s2 = 3.0 * mean - s1 - s3;
  return {s1, std::clamp(s2, s3, s1), s3};
}

PrincipalStresses principal_stresses(const SymTensor& t) {
  double a[3][3] = {{t[0], t[3], t[5]}, {t[3], t[1], t[4]}, {t[5], t[4], t[2]}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double scale = std::abs(t[0]) + std::abs(t[1]) + std::abs(t[2]) + std::abs(t[3]) +
                       std::abs(t[4]) + std::abs(t[5]);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = std::abs(a[0][1]) + std::abs(a[1][2]) + std::abs(a[0][2]);
    if (off <= 1e-15 * scale || off == 0.0) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        // Rotation zeroing a[p][q] (Golub & Van Loan, symmetric Schur).
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double tn = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(tn * tn + 1.0), s = tn * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] > a[j][j]; });
  PrincipalStresses out;
  for (int n = 0; n < 3; ++n) {
    out.values[n] = a[order[n]][order[n]];
    out.axes[n] = {v[0][order[n]], v[1][order[n]], v[2][order[n]]};
  }
  // The sign rule, then the third axis from the first two: the rotations
  // keep v orthonormal, so the cross product is unit to rounding.
  out.axes[0] = lower_hemisphere(out.axes[0]);
  out.axes[1] = lower_hemisphere(out.axes[1]);
  out.axes[2] = cross(out.axes[0], out.axes[1]);
  return out;
}

Vec3 lower_hemisphere(Vec3 u) {
  // A tolerance, not an exact zero: rounding must not send a horizontal
  // axis to the opposite trend.
  constexpr double kHorizontal = 1e-12;
  bool flip;
  if (std::abs(u.z) > kHorizontal) flip = u.z > 0;
  else if (std::abs(u.y) > kHorizontal) flip = u.y < 0;
  else flip = u.x < 0;
  return flip ? -1.0 * u : u;
}

TrendPlunge trend_plunge(Vec3 u) {
  const Vec3 d = lower_hemisphere(u);
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  const double plunge = std::asin(std::clamp(-d.z, 0.0, 1.0)) * kDegrees;
  const double horizontal = std::hypot(d.x, d.y);
  double trend = horizontal < 1e-12 ? 0.0 : std::atan2(d.x, d.y) * kDegrees;
  if (trend < 0) trend += 360.0;
  if (trend >= 360.0) trend -= 360.0;
  return {trend, plunge};
}

}  // namespace adit::viz
