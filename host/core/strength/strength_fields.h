// Strength factor fields on grids and walls: what `adit solve` and the
// desktop program call once a material has a failure criterion.
//
//   Grid3D g = ...;                      // with a "stress" field from the solver
//   auto envelope = criterion.configure(params);
//   add_strength_factor(g, *envelope, {StrengthMethod::ShearRatio});
//   // g.fields.find("strength_factor") now holds one value per grid point
#pragma once

#include "core/strength/strength_factor.h"

#include <adit/failure_criterion.h>
#include <adit/fields.h>
#include <adit/geometry.h>
#include <adit/grid.h>

#include <vector>

namespace adit::core {

constexpr const char* kStrengthFactorField = "strength_factor";

struct StrengthOptions {
  StrengthMethod method = StrengthMethod::StressRatio;  // the model file's default
  // Values above this, including the +inf of a state without shear, are
  // stored as the ceiling so colour maps and isosurfaces get finite ranges.
  double ceiling = 1000.0;
};

// Strength factors for the items of a field set, from its "stress"
// SymTensor field (compression positive), or, without one, from its "sigma1"
// and "sigma3" scalar fields (and "sigma2", which a criterion in which sigma2
// matters requires). NaN stays NaN. Throws adit::Error naming
// `owner` and the missing or malformed field.
std::vector<double> strength_factors(const FieldSet& fields, const FailureEnvelope& envelope,
                                     const StrengthOptions& options, const std::string& owner);

// Adds or replaces the scalar field "strength_factor" (one value per item).
void add_strength_factor(FieldSet& fields, const FailureEnvelope& envelope, StrengthMethod method);
void add_strength_factor(FieldSet& fields, const FailureEnvelope& envelope,
                         const StrengthOptions& options, const std::string& owner = "field set");

// On a grid: points masked as inside an opening get NaN.
void add_strength_factor(Grid3D& grid, const FailureEnvelope& envelope,
                         const StrengthOptions& options = {});

// On a wall: to point_fields and to cell_fields, each that carries stresses;
// throws adit::Error naming the surface when neither does.
void add_strength_factor(TriangleSurface& wall, const FailureEnvelope& envelope,
                         const StrengthOptions& options = {});

}  // namespace adit::core
