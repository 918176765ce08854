// Principal stresses of a symmetric tensor stored as xx, yy, zz, xy, yz, zx
// (the SDK order), the one implementation the solver's wall results, the
// grids, probes and visualizers all use. Stresses are compression positive,
// so sigma1 is the largest eigenvalue. Axes x east, y north, z up.
//
// Convention (docs/architecture.md, "Signs and frames"):
//   values[0] >= values[1] >= values[2]          (sigma1 >= sigma2 >= sigma3)
//   axes[0] (sigma1) and axes[1] (sigma2) point into the lower hemisphere:
//     downward (z < 0); a horizontal one (|z| <= 1e-12) north (y > 0), or
//     east (x > 0) when it points along x (lower_hemisphere below)
//   axes[2] = axes[0] x axes[1]                  (the triad is right-handed;
//     sigma3 may point upward)
// Trend and plunge describe an axis as a line: that of its lower-hemisphere
// direction, so every principal axis has a plunge in [0, 90].
#pragma once

#include <adit/geometry.h>

#include <array>

namespace adit::viz {

using SymTensor = std::array<double, 6>;  // xx, yy, zz, xy, yz, zx

struct PrincipalStresses {
  std::array<double, 3> values;  // sigma1 >= sigma2 >= sigma3
  std::array<Vec3, 3> axes;      // unit, the convention above
};

// Eigenvalues only, in closed form (trigonometric solution of the cubic);
// cheap enough to call per grid point.
std::array<double, 3> principal_values(const SymTensor& t);

// Eigenvalues and eigenvectors by cyclic Jacobi rotations: robust for
// repeated eigenvalues, accurate to rounding (the tensor is rebuilt as
// R diag(values) R^T to about 1e-15 of its largest entry).
PrincipalStresses principal_stresses(const SymTensor& t);

// The unit vector u or -u that points into the lower hemisphere, as above.
Vec3 lower_hemisphere(Vec3 u);

struct TrendPlunge {
  double trend;   // degrees clockwise from north (+y), [0, 360)
  double plunge;  // degrees below horizontal, [0, 90]
};

// Of the line along the unit vector u (u and -u give the same).
TrendPlunge trend_plunge(Vec3 u);

}  // namespace adit::viz
