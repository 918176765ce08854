// The material's failure criterion found in the plugin registry and
// configured with the model's parameters: what `adit solve`, `adit probe`,
// `adit viz` and the desktop program use to add strength factor fields.
#pragma once

#include "core/model/model.h"
#include "core/plugins/plugin_registry.h"
#include "core/strength/strength_fields.h"

#include <adit/failure_criterion.h>

#include <memory>
#include <string>
#include <vector>

namespace adit::core {

struct MaterialStrength {
  std::string criterion;  // component id, "adit.failure_criterion.mohr_coulomb"
  std::string plugin;     // the library's plugin id, "adit.mohr_coulomb"
  ParamValues parameters;  // the model's values over the described defaults
  StrengthOptions options;
  // A guarded proxy (core/plugins/guarded_results.h): it holds the plugin
  // library itself, so nothing here depends on member order.
  std::unique_ptr<FailureEnvelope> envelope;

  // Adds the "strength_factor" field (docs/strength-factor.md).
  void add_to(TriangleSurface& wall) const;
  void add_to(Grid3D& grid) const;
  // One factor per item of a field set with a "stress" field.
  std::vector<double> factors(const FieldSet& fields, const std::string& owner) const;
};

// The criterion by component id ("adit.failure_criterion.mohr_coulomb") or by the id of a plugin
// with exactly one criterion ("adit.mohr_coulomb"): model files name either.
// Throws adit::Error listing the available criteria.
const ComponentEntry& find_failure_criterion(const PluginRegistry& registry, const std::string& name);
// The same among `components`; messages start with `where`, the key path.
const ComponentEntry& find_failure_criterion(const std::vector<ComponentEntry>& components, const std::string& name,
                                             const std::string& where);

// nullptr when `choice` is empty. Configured at once, so a bad parameter is
// reported before any solve: throws adit::Error naming material.criterion and
// carrying the criterion's own message.
std::unique_ptr<MaterialStrength> configure_material_strength(const PluginRegistry& registry,
                                                              const std::optional<PluginChoice>& choice,
                                                              StrengthFactorMethod method);

}  // namespace adit::core
