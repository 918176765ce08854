#include "render/level_plans.h"

#include "render/visual_layers.h"

#include <adit/error.h>
#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adit::render {

std::string drawing_name(const std::string& plan) { return plan + " drawing"; }

std::vector<Polyline> at_elevation(std::vector<Polyline> drawing, double elevation, double lift) {
  for (Polyline& line : drawing)
    for (Vec3& p : line.points) p.z = elevation + lift;
  return drawing;
}

double drawing_lift(const std::vector<Polyline>& drawing) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const Polyline& line : drawing)
    for (const Vec3& p : line.points) {
      lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
      lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
    }
  const double extent = lo[0] <= hi[0] ? std::hypot(hi[0] - lo[0], hi[1] - lo[1]) : 0.0;
  return std::max(0.01, extent / 1000.0);
}

core::VisualLayerData level_plan_layer(const core::PluginRegistry& registry, const core::LevelPlanSpec& plan) {
  std::ostringstream elevation;
  elevation.precision(17);
  elevation << plan.elevation;
  LayerSpec spec;
  spec.plugin = "adit.visualizer.cutting_plane";
  try {
    core::VisualLayerData layer = layer_data(registry, spec);
    layer.parameters.set("orientation", std::string("plan"));
    layer.parameters.set("positions", elevation.str());
    layer.parameters.set("field", plan.field);
    layer.parameters.set("grid", plan.grid);
    // The entry's own parameters go through the same checks as --layer's.
    for (const auto& [name, value] : plan.parameters.all()) {
      std::string text;
      if (const auto* s = std::get_if<std::string>(&value))
        text = *s;
      else if (const auto* b = std::get_if<bool>(&value))
        text = *b ? "true" : "false";
      else if (const auto* i = std::get_if<long long>(&value))
        text = std::to_string(*i);
      else if (const auto* d = std::get_if<double>(&value))
        text = parameter_detail::format_number(*d);
      spec.assignments.push_back(name + "=" + text);
    }
    const core::VisualLayerData checked = layer_data(registry, spec);
    for (const auto& [name, value] : plan.parameters.all()) layer.parameters.set(name, checked.parameters.all().at(name));
    return layer;
  } catch (const Error& e) {
    throw Error("level plan '" + plan.name + "': " + e.what());
  }
}

void keep_level_plan(Scene& scene, const std::string& plan) {
  const std::string drawing = drawing_name(plan);
  scene.layers.erase(std::remove_if(scene.layers.begin(), scene.layers.end(),
                                    [&](const SceneLayer& l) { return l.name != plan && l.name != drawing; }),
                     scene.layers.end());
  scene.colour_bars.erase(
      std::remove_if(scene.colour_bars.begin(), scene.colour_bars.end(),
                     [&](const ColourBar& bar) {
                       return std::none_of(scene.layers.begin(), scene.layers.end(), [&](const SceneLayer& l) {
                         return (l.style.use_scalars || bar.hue_confidence) && l.field == bar.title;
                       });
                     }),
      scene.colour_bars.end());
}

}  // namespace adit::render
