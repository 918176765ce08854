// Affine maps for block inserts and entity coordinate systems (OCS).
#pragma once

#include <adit/geometry.h>

namespace adit::dxf {

struct Affine {
  double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

  Vec3 apply(Vec3 p) const;
  Affine then(const Affine& outer) const;  // outer(this(p))
  double determinant() const;              // of the linear part; < 0 mirrors
  double max_stretch() const;              // largest column norm: lengths grow by at most this

  static Affine translation(Vec3 t);
  static Affine scaling(Vec3 s);
  static Affine rotation_z(double degrees);
  // OCS to WCS for an extrusion direction, by the DXF arbitrary axis
  // algorithm: Ax = Wy x N when |Nx| and |Ny| < 1/64, else Wz x N; Ay = N x Ax.
  static Affine ocs_to_wcs(Vec3 extrusion);
};

}  // namespace adit::dxf
