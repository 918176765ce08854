// How a document's level plans (DocumentSettings::level_plans) are saved:
// each as its "level_plans" entry again, with what the desktop program
// changed on its plane layer carried into it, and its drawing and layer
// left out of the model's polyline sets and visuals.
#pragma once

#include "core/document/document.h"

#include <optional>
#include <set>

namespace adit::core {

// The entry to save for `plan`: as read when it never opened; nothing when
// its layer was removed or is no longer one plan plane (another
// orientation, several positions), since the layer then saves as a visual
// of its own. Otherwise the layer's name, elevation (its position), field
// and grid, and its parameters with every layer parameter that changed
// since the plan opened.
std::optional<LevelPlanSpec> saved_level_plan(const Document& document,
                                              const DocumentLevelPlan& plan);

// The layers and drawings that saving folds into level plan entries.
std::set<EntityId> level_plan_entities(const Document& document);

}  // namespace adit::core
