// Principal stresses of a symmetric tensor stored as xx, yy, zz, xy, yz, zx
// (the SDK order). Stresses are compression positive, so sigma1 is the
// largest eigenvalue: values[0] >= values[1] >= values[2].
#pragma once

#include <adit/geometry.h>

#include <array>

namespace adit::viz {

using SymTensor = std::array<double, 6>;  // xx, yy, zz, xy, yz, zx

struct PrincipalStresses {
  std::array<double, 3> values;  // sigma1 >= sigma2 >= sigma3
  std::array<Vec3, 3> axes;      // unit, right-handed: axes[2] = axes[0] x axes[1]
};

// Eigenvalues only, in closed form (trigonometric solution of the cubic);
// cheap enough to call per grid point.
std::array<double, 3> principal_values(const SymTensor& t);

// Eigenvalues and eigenvectors by cyclic Jacobi rotations: robust for
// repeated eigenvalues, accurate to rounding.
PrincipalStresses principal_stresses(const SymTensor& t);

}  // namespace adit::viz
