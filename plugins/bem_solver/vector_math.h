// Small fixed-size helpers on adit::Vec3 and 3x3 matrices used by the
// integration loops (kept free of Eigen so they inline into hot code).
#pragma once

#include <adit/geometry.h>

#include <array>
#include <cmath>

namespace adit::bem {

// Row-major 3x3: m[3 * row + col].
using Mat3 = std::array<double, 9>;

inline void add_scaled(Mat3& acc, const Mat3& m, double s) {
  for (int k = 0; k < 9; ++k) acc[k] += s * m[k];
}
inline Vec3 mul(const Mat3& m, Vec3 v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}
inline double component(Vec3 v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }

// Symmetric tensor (xx, yy, zz, xy, yz, zx) as a full 3x3.
inline Mat3 full_from_sym(const std::array<double, 6>& s) {
  return {s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2]};
}
inline std::array<double, 6> sym_from_full(const Mat3& m) {
  return {m[0], m[4], m[8], 0.5 * (m[1] + m[3]), 0.5 * (m[5] + m[7]), 0.5 * (m[2] + m[6])};
}

}  // namespace adit::bem
