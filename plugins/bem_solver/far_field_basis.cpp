#include "far_field_basis.h"

#include <algorithm>

namespace adit::bem {

// Local z_c = 0 (the mesh is centred on its bounding box), so the linear
// basis is -z_local and sigma(z) = -(S + (z_ref - z_origin) G) - (-z_local) G.
BasisCoefficients basis_coefficients(const FieldStress& field, double z_origin) {
  BasisCoefficients c{};
  for (int k = 0; k < 6; ++k) {
    if (field.gravitational) {
      c[k] = -(field.stress[k] + (field.reference_elevation - z_origin) * field.gradient[k]);
      c[k + 6] = -field.gradient[k];
    } else {
      c[k] = -field.stress[k];
    }
  }
  return c;
}

std::array<double, 6> far_field_at(const FieldStress& field, double z_model) {
  std::array<double, 6> s{};
  const double depth = field.gravitational ? std::max(0.0, field.reference_elevation - z_model) : 0.0;
  for (int k = 0; k < 6; ++k) s[k] = -(field.stress[k] + depth * field.gradient[k]);
  return s;
}

}  // namespace adit::bem
