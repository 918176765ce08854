// Level plans (issue 13, section 5): a mine level's drawing (a DXF of the
// drifts and stopes on one level) shown at its elevation, with a scalar
// (stress, strength factor, event or energy density, velocity) contoured
// on a horizontal plane at that elevation beneath it. A model's
// "level_plans" entry (docs/model-format.md) opens as two entities: the
// drawing as a polyline set "<name> drawing" and a plan cutting plane
// layer "<name>"; `adit render --level-plan NAME` draws only those two.
// The document keeps the entry (core::DocumentLevelPlan), so a saved model
// holds it again (core/document/level_plan_entries.h).
#pragma once

#include "core/document/entity.h"
#include "core/model/model.h"
#include "core/plugins/plugin_registry.h"
#include "render/scene.h"

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::render {

// The polyline set's name for a plan's drawing.
std::string drawing_name(const std::string& plan);

// The drawing placed at `elevation`: every point's z set to it plus
// `lift`, so the lines lie just above the plane they label (0: exactly on
// it, where the plane's fill could hide them).
std::vector<Polyline> at_elevation(std::vector<Polyline> drawing, double elevation, double lift);

// The lift of a drawing: 1/1000 of its horizontal extent, at least 1 cm.
double drawing_lift(const std::vector<Polyline>& drawing);

// The cutting plane layer of a plan: adit.visualizer.cutting_plane in plan
// orientation at the plan's elevation, its field and grid, the entry's
// parameters over the plugin's defaults. Throws adit::Error naming the plan
// and the parameter when one is not the plugin's or out of its range.
core::VisualLayerData level_plan_layer(const core::PluginRegistry& registry, const core::LevelPlanSpec& plan);

// Only what the plan shows stays in the scene: its plane and its drawing;
// the colour bars of fields no longer drawn go.
void keep_level_plan(Scene& scene, const std::string& plan);

}  // namespace adit::render
