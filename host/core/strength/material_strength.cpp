#include "core/strength/material_strength.h"

#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

namespace adit::core {

void MaterialStrength::add_to(TriangleSurface& wall) const {
  call_plugin(criterion, [&] { add_strength_factor(wall, *envelope, options); });
}

void MaterialStrength::add_to(Grid3D& grid) const {
  call_plugin(criterion, [&] { add_strength_factor(grid, *envelope, options); });
}

std::vector<double> MaterialStrength::factors(const FieldSet& fields, const std::string& owner) const {
  return call_plugin(criterion, [&] { return strength_factors(fields, *envelope, options, owner); });
}

const ComponentEntry& find_failure_criterion(const PluginRegistry& registry, const std::string& name) {
  return find_failure_criterion(registry.components(), name, "material.criterion.plugin");
}

const ComponentEntry& find_failure_criterion(const std::vector<ComponentEntry>& components, const std::string& name,
                                             const std::string& where) {
  for (const ComponentEntry& e : components)
    if (e.id == name && e.kind == Kind::FailureCriterion) return e;
  const ComponentEntry* by_plugin = nullptr;
  std::string available;
  for (const ComponentEntry& e : components) {
    if (e.kind != Kind::FailureCriterion) continue;
    available += (available.empty() ? "" : ", ") + e.id;
    if (e.plugin_id != name) continue;
    if (by_plugin)
      throw Error(where + ": plugin '" + name + "' has several failure criteria; name one: " +
                  by_plugin->id + ", " + e.id);
    by_plugin = &e;
  }
  if (by_plugin) return *by_plugin;
  throw Error(where + ": no failure criterion '" + name + "'; available: " +
              (available.empty() ? std::string("none") : available));
}

std::unique_ptr<MaterialStrength> configure_material_strength(const PluginRegistry& registry,
                                                              const std::optional<PluginChoice>& choice,
                                                              StrengthFactorMethod method) {
  if (!choice) return nullptr;
  const ComponentEntry& entry = find_failure_criterion(registry, choice->plugin);
  auto strength = std::make_unique<MaterialStrength>();
  strength->criterion = entry.id;
  strength->plugin = entry.plugin_id;
  // Parameters the model leaves out take their described defaults, so the
  // record of a run holds every value used, whatever the criterion does.
  strength->parameters = default_values(entry.parameters);
  for (const auto& [name, value] : choice->parameters.all()) strength->parameters.set(name, value);
  strength->options.method = parse_strength_method(strength_factor_method_name(method));
  try {
    strength->envelope = registry.create<FailureCriterion>(entry.id)->configure(strength->parameters);
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    // The criterion's own message names the parameter; add where it came from.
    throw Error("material.criterion ('" + entry.id + "'): " + e.what());
  }
  return strength;
}

}  // namespace adit::core
