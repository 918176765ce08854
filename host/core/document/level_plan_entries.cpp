#include "core/document/level_plan_entries.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace adit::core {
namespace {

const std::string* text_parameter(const ParamValues& values, const char* name) {
  const auto it = values.all().find(name);
  return it == values.all().end() ? nullptr : std::get_if<std::string>(&it->second);
}

// One finite number and nothing else ("10", " 10.5 "), as the plan's layer writes it.
std::optional<double> single_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  while (*end == ' ') ++end;
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

// Parameters the entry holds as its own keys, not in its "parameters".
bool entry_key(const std::string& name) {
  return name == "orientation" || name == "positions" || name == "field" || name == "grid";
}

}  // namespace

std::optional<LevelPlanSpec> saved_level_plan(const Document& document,
                                              const DocumentLevelPlan& plan) {
  if (plan.layer == kNoEntity) return plan.spec;
  const Entity* entity = document.find(plan.layer);
  const auto* layer = entity ? std::get_if<VisualLayerData>(&entity->data) : nullptr;
  if (!layer) return std::nullopt;
  const ParamValues& now = layer->parameters;
  const std::string* orientation = text_parameter(now, "orientation");
  const std::string* positions = text_parameter(now, "positions");
  const std::optional<double> elevation = positions ? single_number(*positions) : std::nullopt;
  if (!orientation || *orientation != "plan" || !elevation) return std::nullopt;

  LevelPlanSpec spec = plan.spec;
  spec.name = entity->name;
  spec.elevation = *elevation;
  if (const std::string* field = text_parameter(now, "field")) spec.field = *field;
  if (const std::string* grid = text_parameter(now, "grid")) spec.grid = *grid;
  for (const auto& [name, value] : now.all()) {
    if (entry_key(name)) continue;
    const auto opened = plan.opened_parameters.all().find(name);
    const bool changed = opened == plan.opened_parameters.all().end() || !(opened->second == value);
    // The entry's own values stay as written (the layer holds them checked
    // and typed by the plugin: "4900" as 4900) unless edited since.
    if (changed) spec.parameters.set(name, value);
  }
  return spec;
}

std::set<EntityId> level_plan_entities(const Document& document) {
  std::set<EntityId> folded;
  for (const DocumentLevelPlan& plan : document.settings().level_plans) {
    if (plan.layer == kNoEntity || !saved_level_plan(document, plan)) continue;
    folded.insert(plan.layer);
    if (plan.drawing != kNoEntity) folded.insert(plan.drawing);
  }
  return folded;
}

}  // namespace adit::core
