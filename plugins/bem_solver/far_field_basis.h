// The twelve unit far fields kept for superposition (tension positive):
//   k = 0..5   constant unit tensor E_k (xx, yy, zz, xy, yz, zx)
//   k = 6..11  E_{k-6} * (z_c - z), linear in depth about the mesh centre z_c
// A user field (compression positive, SDK FieldStress) is a combination of
// them wherever no wall lies above the gravitational reference elevation.
#pragma once

#include <adit/solver.h>

#include <array>

namespace adit::bem {

constexpr int kBasisCount = 12;
using BasisCoefficients = std::array<double, kBasisCount>;

// Unit symmetric tensor k (0..5) as 6 components.
inline std::array<double, 6> unit_tensor(int k) {
  std::array<double, 6> e{0, 0, 0, 0, 0, 0};
  e[k] = 1.0;
  return e;
}

// z_ref_local / z_c are in the solver's local frame (model z minus origin z).
BasisCoefficients basis_coefficients(const FieldStress& field, double z_origin);

// Tension-positive far-field tensor at local point z (model z = z + z_origin).
std::array<double, 6> far_field_at(const FieldStress& field, double z_model);

}  // namespace adit::bem
