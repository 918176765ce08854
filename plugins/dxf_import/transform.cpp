#include "transform.h"

#include <algorithm>
#include <cmath>

namespace adit::dxf {

Vec3 Affine::apply(Vec3 p) const {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
          m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
}

Affine Affine::then(const Affine& outer) const {
  Affine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      double v = j == 3 ? outer.m[i][3] : 0.0;
      for (int k = 0; k < 3; ++k) v += outer.m[i][k] * m[k][j];
      r.m[i][j] = v;
    }
  return r;
}

double Affine::determinant() const {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

double Affine::max_stretch() const {
  double s = 0;
  for (int j = 0; j < 3; ++j)
    s = std::max(s, std::sqrt(m[0][j] * m[0][j] + m[1][j] * m[1][j] + m[2][j] * m[2][j]));
  return s;
}

Affine Affine::translation(Vec3 t) {
  Affine a;
  a.m[0][3] = t.x, a.m[1][3] = t.y, a.m[2][3] = t.z;
  return a;
}

Affine Affine::scaling(Vec3 s) {
  Affine a;
  a.m[0][0] = s.x, a.m[1][1] = s.y, a.m[2][2] = s.z;
  return a;
}

Affine Affine::rotation_z(double degrees) {
  const double r = degrees * std::acos(-1.0) / 180.0;
  const double c = std::cos(r), s = std::sin(r);
  Affine a;
  a.m[0][0] = c, a.m[0][1] = -s;
  a.m[1][0] = s, a.m[1][1] = c;
  return a;
}

Affine Affine::ocs_to_wcs(Vec3 extrusion) {
  const Vec3 n = normalized(extrusion);
  const Vec3 ax = normalized(std::abs(n.x) < 1.0 / 64 && std::abs(n.y) < 1.0 / 64 ? cross({0, 1, 0}, n)
                                                                             : cross({0, 0, 1}, n));
  const Vec3 ay = normalized(cross(n, ax));
  Affine a;
  const Vec3 col[3] = {ax, ay, n};
  for (int j = 0; j < 3; ++j) {
    a.m[0][j] = col[j].x;
    a.m[1][j] = col[j].y;
    a.m[2][j] = col[j].z;
  }
  return a;
}

}  // namespace adit::dxf
