#include "core/model/field_stress.h"

#include "core/model/orientation.h"

#include <adit/error.h>

#include <cmath>

namespace adit::core {
namespace {

// Principal directions given by hand are rounded to whole degrees, so they
// are perpendicular only to about half a degree; 2 degrees leaves room for
// that while still catching a mistyped trend or plunge.
const double kMaxPerpendicularityError = std::sin(2.0 * 3.14159265358979323846 / 180.0);


void add_outer(StressTensor& t, double scale, Vec3 d) {
  t[0] += scale * d.x * d.x;
  t[1] += scale * d.y * d.y;
  t[2] += scale * d.z * d.z;
  t[3] += scale * d.x * d.y;
  t[4] += scale * d.y * d.z;
  t[5] += scale * d.z * d.x;
}

const char* sigma_key(int i) {
  static const char* names[] = {"sigma1", "sigma2", "sigma3"};
  return names[i];
}

}  // namespace

StressTensor tensor_from_principal(const std::array<PrincipalStress, 3>& principal,
                                   const Axes& axes) {
  Vec3 d[3];
  for (int i = 0; i < 3; ++i)
    d[i] = model_vector_from_trend_plunge(axes, {principal[i].trend, principal[i].plunge});
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(dot(d[i], d[j])) > kMaxPerpendicularityError)
        throw Error(std::string("field_stress.") + sigma_key(j) + ": direction is not "
                    "perpendicular to " + sigma_key(i) + " (within 2 degrees)");
  // Make the frame exactly orthonormal so the tensor has exactly the given
  // principal values: keep sigma1, project sigma2, sigma3 = +-(d1 x d2).
  Vec3 d2 = normalized(d[1] - dot(d[1], d[0]) * d[0]);
  Vec3 d3 = cross(d[0], d2);
  if (dot(d3, d[2]) < 0) d3 = -1.0 * d3;
  StressTensor t{0, 0, 0, 0, 0, 0};
  add_outer(t, principal[0].magnitude, d[0]);
  add_outer(t, principal[1].magnitude, d2);
  add_outer(t, principal[2].magnitude, d3);
  return t;
}

StressTensor gravity_gradient(const GravitySpec& gravity, const Axes& axes) {
  if (gravity.form == GravitySpec::Form::Gradient) return gravity.gradient;
  StressTensor t{0, 0, 0, 0, 0, 0};
  const Vec3 vertical = model_vector_from_trend_plunge(axes, {0.0, 90.0});
  const Vec3 h1 = model_vector_from_trend_plunge(axes, {gravity.k_trend, 0.0});
  const Vec3 h2 = model_vector_from_trend_plunge(axes, {gravity.k_trend + 90.0, 0.0});
  add_outer(t, gravity.unit_weight, vertical);
  add_outer(t, gravity.k[0] * gravity.unit_weight, h1);
  add_outer(t, gravity.k[1] * gravity.unit_weight, h2);
  return t;
}

FieldStress to_field_stress(const FieldStressSpec& spec, const Axes& axes) {
  FieldStress out;
  out.stress = spec.form == FieldStressSpec::Form::Components
                   ? spec.components
                   : tensor_from_principal(spec.principal, axes);
  if (spec.gravity) {
    const VerticalAxis vertical = vertical_axis(axes);
    if (vertical.index != 2 || vertical.sign != 1)
      throw Error("field_stress.gravity: needs the model's z axis to point up "
                  "(axes.z = \"up\"); depth is measured along -z");
    out.gravitational = true;
    out.reference_elevation = spec.gravity->reference_elevation;
    out.gradient = gravity_gradient(*spec.gravity, axes);
  }
  return out;
}

}  // namespace adit::core
