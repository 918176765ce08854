// The model file's far-field stress (components or principal stresses with
// trend and plunge; optional gravity) as the SDK's adit::FieldStress.
#pragma once

#include <adit/viz/axes.h>
#include "core/model/model.h"

#include <adit/solver.h>

namespace adit::core {

// Throws adit::Error naming the "field_stress..." key when the principal
// directions are not mutually perpendicular (within 2 degrees), or when
// gravity is asked for but the model's z axis does not point up (the SDK's
// FieldStress measures depth along -z).
FieldStress to_field_stress(const FieldStressSpec& spec, const Axes& axes);

// sum_i magnitude_i * d_i d_i^T in model axes, d_i from trend and plunge.
StressTensor tensor_from_principal(const std::array<PrincipalStress, 3>& principal,
                                   const Axes& axes);

// The vertical gradient of the gravity spec in model axes (MPa per m depth).
StressTensor gravity_gradient(const GravitySpec& gravity, const Axes& axes);

}  // namespace adit::core
