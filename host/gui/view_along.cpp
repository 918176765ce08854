#include "gui/view_along.h"

#include "gui/app.h"

#include <adit/error.h>

#include <cmath>

namespace adit::gui {

namespace {
constexpr const char* kCuttingPlaneId = "adit.visualizer.cutting_plane";
}

std::optional<glm::vec3> cutting_plane_normal(const core::VisualLayerData& layer) {
  if (layer.plugin != kCuttingPlaneId) return std::nullopt;
  const ParamValues& p = layer.parameters;
  const std::string orientation = p.has("orientation") ? p.text("orientation") : "plan";
  if (orientation == "plan") return glm::vec3(0, 0, 1);
  if (orientation == "north-south")
    return glm::vec3(1, 0, 0);  // the plane runs north-south: normal east
  if (orientation == "east-west") return glm::vec3(0, 1, 0);
  auto component = [&](const char* name) { return p.has(name) ? float(p.real(name)) : 0.0f; };
  const glm::vec3 n(component("normal_x"), component("normal_y"), component("normal_z"));
  if (!(std::abs(n.x) + std::abs(n.y) + std::abs(n.z) > 0.0f)) return std::nullopt;
  return n;
}

void view_along_cutting_plane(App& app, const std::string& layer_name) {
  core::EntityId id = layer_name.empty()
                          ? app.selected
                          : app.document.find_by_name(core::EntityKind::VisualLayer, layer_name);
  const std::string shown =
      layer_name.empty() ? std::string("the selected entity") : "layer '" + layer_name + "'";
  if (id == core::kNoEntity || !app.document.contains(id) ||
      app.document.at(id).kind() != core::EntityKind::VisualLayer)
    throw Error(layer_name.empty() ? "select a cutting plane layer first"
                                   : "no visual layer named '" + layer_name + "'");
  const auto normal =
      cutting_plane_normal(std::get<core::VisualLayerData>(app.document.at(id).data));
  if (!normal) throw Error(shown + " is not a cutting plane with a normal");
  app.viewport.look_along(-*normal);
}

}  // namespace adit::gui
