#include "core/model/model.h"

namespace adit::core {
namespace {

bool same_params(const ParamValues& a, const ParamValues& b) { return a.all() == b.all(); }

bool same_vec(Vec3 a, Vec3 b) { return a == b; }

bool same_input(const PartInput& a, const PartInput& b) {
  if (a.polyline_set != b.polyline_set || a.polyline.has_value() != b.polyline.has_value() ||
      a.boundary_of.has_value() != b.boundary_of.has_value())
    return false;
  if (a.boundary_of && (a.boundary_of->part != b.boundary_of->part || a.boundary_of->end != b.boundary_of->end))
    return false;
  return !a.polyline || same_polyline(*a.polyline, *b.polyline);
}

template <class T, class Eq>
bool same_list(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!eq(a[i], b[i])) return false;
  return true;
}

bool same_gravity(const GravitySpec& a, const GravitySpec& b) {
  return a.reference_elevation == b.reference_elevation && a.form == b.form &&
         a.gradient == b.gradient && a.unit_weight == b.unit_weight && a.k == b.k &&
         a.k_trend == b.k_trend;
}

bool same_principal(const PrincipalStress& a, const PrincipalStress& b) {
  return a.magnitude == b.magnitude && a.trend == b.trend && a.plunge == b.plunge;
}

}  // namespace

const char* boundary_end_name(BoundaryEnd end) {
  switch (end) {
    case BoundaryEnd::Near: return "near";
    case BoundaryEnd::Far: return "far";
    case BoundaryEnd::All: break;
  }
  return "all";
}

std::optional<BoundaryEnd> boundary_end_from_name(const std::string& name) {
  for (BoundaryEnd end : {BoundaryEnd::Near, BoundaryEnd::Far, BoundaryEnd::All})
    if (name == boundary_end_name(end)) return end;
  return std::nullopt;
}

const char* strength_factor_method_name(StrengthFactorMethod method) {
  return method == StrengthFactorMethod::ShearRatio ? "shear_ratio" : "stress_ratio";
}

bool same_polyline(const Polyline& a, const Polyline& b) {
  return a.name == b.name && a.layer == b.layer && a.closed == b.closed &&
         same_list(a.points, b.points, same_vec);
}

bool operator==(const PluginChoice& a, const PluginChoice& b) {
  return a.plugin == b.plugin && same_params(a.parameters, b.parameters);
}

bool operator==(const MaterialSpec& a, const MaterialSpec& b) {
  return a.name == b.name && a.E == b.E && a.nu == b.nu && a.criterion == b.criterion;
}

bool operator==(const FieldStressSpec& a, const FieldStressSpec& b) {
  if (a.form != b.form || a.gravity.has_value() != b.gravity.has_value()) return false;
  if (a.gravity && !same_gravity(*a.gravity, *b.gravity)) return false;
  // Only the form in use is part of the model file.
  if (a.form == FieldStressSpec::Form::Components) return a.components == b.components;
  for (int i = 0; i < 3; ++i)
    if (!same_principal(a.principal[i], b.principal[i])) return false;
  return true;
}

bool operator==(const AnalysisSpec& a, const AnalysisSpec& b) {
  return a.solver == b.solver && same_params(a.parameters, b.parameters) &&
         a.strength_factor == b.strength_factor;
}

bool operator==(const RecipePart& a, const RecipePart& b) {
  return a.name == b.name && a.plugin == b.plugin && same_params(a.parameters, b.parameters) &&
         same_list(a.inputs, b.inputs, same_input);
}

bool operator==(const GridSpec& a, const GridSpec& b) {
  return a.name == b.name && a.origin == b.origin && a.size == b.size && a.cells == b.cells;
}

bool operator==(const DatasetSpec& a, const DatasetSpec& b) {
  return a.name == b.name && a.file == b.file && a.importer == b.importer &&
         same_params(a.parameters, b.parameters);
}

bool operator==(const LevelPlanSpec& a, const LevelPlanSpec& b) {
  return a.name == b.name && a.drawing == b.drawing && a.importer == b.importer && a.elevation == b.elevation &&
         a.field == b.field && a.grid == b.grid && same_params(a.parameters, b.parameters);
}

bool operator==(const VisualSpec& a, const VisualSpec& b) {
  return a.name == b.name && a.plugin == b.plugin && same_params(a.parameters, b.parameters) &&
         a.visible == b.visible;
}

bool operator==(const Model& a, const Model& b) {
  auto same_set = [](const PolylineSetSpec& x, const PolylineSetSpec& y) {
    return x.name == y.name && same_list(x.polylines, y.polylines, same_polyline);
  };
  auto same_excavation = [](const ExcavationSpec& x, const ExcavationSpec& y) {
    return x.name == y.name && x.surface == y.surface && x.importer == y.importer &&
           x.recipe == y.recipe;
  };
  return a.units.length == b.units.length && a.units.stress == b.units.stress &&
         a.axes == b.axes && a.material == b.material && a.materials == b.materials &&
         a.field_stress == b.field_stress &&
         same_list(a.polyline_sets, b.polyline_sets, same_set) &&
         same_list(a.excavations, b.excavations, same_excavation) && a.grids == b.grids &&
         a.datasets == b.datasets && a.level_plans == b.level_plans && a.visuals == b.visuals && a.analysis == b.analysis &&
         a.plugins == b.plugins;
}

}  // namespace adit::core
