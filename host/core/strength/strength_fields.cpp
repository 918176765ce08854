#include "core/strength/strength_fields.h"

#include <adit/viz/principal_stress.h>
#include "core/strength/principal_margin.h"

#include <adit/error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace adit::core {

namespace {

bool has_stresses(const FieldSet& fields) {
  return fields.find("stress") || (fields.find("sigma1") && fields.find("sigma3"));
}

const Field& checked_field(const FieldSet& fields, const std::string& name, FieldKind kind,
                           const std::string& owner) {
  const Field* field = fields.find(name);
  if (!field) throw Error(owner + ": no '" + name + "' field to compute the strength factor from");
  if (field->kind != kind || field->values.size() % field->components() != 0)
    throw Error(owner + ": field '" + name + "' is not a " +
                (kind == FieldKind::SymTensor ? "symmetric tensor" : "scalar") + " field");
  return *field;
}

double stored(double value, double ceiling) {
  return std::isnan(value) ? value : std::min(value, ceiling);
}

}  // namespace

std::vector<double> strength_factors(const FieldSet& fields, const FailureEnvelope& envelope,
                                     const StrengthOptions& options, const std::string& owner) {
  std::vector<double> result;
  if (fields.find("stress") || !fields.find("sigma1")) {
    const Field& stress = checked_field(fields, "stress", FieldKind::SymTensor, owner);
    result.resize(stress.size());
    for (std::size_t i = 0; i < result.size(); ++i) {
      viz::SymTensor t;
      std::copy_n(stress.values.begin() + 6 * i, 6, t.begin());
      const bool finite = std::all_of(t.begin(), t.end(), [](double v) { return std::isfinite(v); });
      if (!finite) {
        result[i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const std::array<double, 3> principal = viz::principal_values(t);
      result[i] = stored(
          strength_factor(envelope, principal[0], principal[1], principal[2], options.method).value,
          options.ceiling);
    }
    return result;
  }
  const Field& sigma1 = checked_field(fields, "sigma1", FieldKind::Scalar, owner);
  const Field& sigma3 = checked_field(fields, "sigma3", FieldKind::Scalar, owner);
  if (sigma1.size() != sigma3.size())
    throw Error(owner + ": fields 'sigma1' and 'sigma3' differ in length (" +
                std::to_string(sigma1.size()) + " and " + std::to_string(sigma3.size()) + ")");
  // A criterion in which sigma2 matters needs it; the others ignore it.
  const Field* sigma2 = nullptr;
  if (as_polyaxial(envelope)) {
    sigma2 = &checked_field(fields, "sigma2", FieldKind::Scalar, owner + " (the criterion depends on sigma2)");
    if (sigma2->size() != sigma1.size())
      throw Error(owner + ": fields 'sigma1' and 'sigma2' differ in length (" + std::to_string(sigma1.size()) +
                  " and " + std::to_string(sigma2->size()) + ")");
  }
  result.resize(sigma1.size());
  for (std::size_t i = 0; i < result.size(); ++i) {
    const StrengthFactor sf =
        sigma2 ? strength_factor(envelope, sigma1.values[i], sigma2->values[i], sigma3.values[i], options.method)
               : strength_factor(envelope, sigma1.values[i], sigma3.values[i], options.method);
    result[i] = stored(sf.value, options.ceiling);
  }
  return result;
}

void add_strength_factor(FieldSet& fields, const FailureEnvelope& envelope, StrengthMethod method) {
  StrengthOptions options;
  options.method = method;
  add_strength_factor(fields, envelope, options);
}

void add_strength_factor(FieldSet& fields, const FailureEnvelope& envelope,
                         const StrengthOptions& options, const std::string& owner) {
  Field field;
  field.name = kStrengthFactorField;
  field.kind = FieldKind::Scalar;
  field.values = strength_factors(fields, envelope, options, owner);
  fields.set(std::move(field));
}

void add_strength_factor(Grid3D& grid, const FailureEnvelope& envelope, const StrengthOptions& options) {
  const std::string owner = "grid '" + grid.name + "'";
  std::vector<double> values = strength_factors(grid.fields, envelope, options, owner);
  if (values.size() != grid.point_count())
    throw Error(owner + ": stress fields have " + std::to_string(values.size()) +
                " values for " + std::to_string(grid.point_count()) + " grid points");
  if (!grid.mask.empty()) {
    if (grid.mask.size() != values.size())
      throw Error(owner + ": mask has " + std::to_string(grid.mask.size()) + " entries for " +
                  std::to_string(values.size()) + " grid points");
    for (std::size_t i = 0; i < values.size(); ++i)
      if (grid.mask[i]) values[i] = std::numeric_limits<double>::quiet_NaN();
  }
  Field field;
  field.name = kStrengthFactorField;
  field.kind = FieldKind::Scalar;
  field.values = std::move(values);
  grid.fields.set(std::move(field));
}

void add_strength_factor(TriangleSurface& wall, const FailureEnvelope& envelope,
                         const StrengthOptions& options) {
  const std::string owner = "surface '" + wall.name + "'";
  const bool on_points = has_stresses(wall.point_fields), on_cells = has_stresses(wall.cell_fields);
  if (!on_points && !on_cells)
    throw Error(owner + ": no 'stress' field (or 'sigma1' and 'sigma3') to compute the strength factor from");
  if (on_points) add_strength_factor(wall.point_fields, envelope, options, owner + " points");
  if (on_cells) add_strength_factor(wall.cell_fields, envelope, options, owner + " cells");
}

}  // namespace adit::core
