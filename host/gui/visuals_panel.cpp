// The Visuals panel: the document's visual layers with a visibility box
// each (a click selects: the properties panel edits the parameters), a
// menu to add a layer of any loaded visualizer, and for a selected cutting
// plane an offset slider that sweeps it through the grid as it is dragged
// (one undo step per drag). A layer whose build runs says so; one that
// shows no progress for a few seconds is "not responding" with an Abandon
// button (its build runs on a thread of its own: the window stays usable).
#include "gui/app.h"
#include "gui/panels.h"

#include "core/document/commands.h"

#include <imgui.h>

#include <cstdio>
#include <string>

namespace adit::gui {
namespace {

void add_layer_menu(App& app) {
  if (ImGui::Button("Add layer...")) ImGui::OpenPopup("add visual layer");
  if (ImGui::BeginPopup("add visual layer")) {
    const std::vector<core::ComponentEntry> visualizers = app.registry.components(Kind::Visualizer);
    if (visualizers.empty()) ImGui::TextDisabled("no visualizer plugin is loaded");
    for (const core::ComponentEntry& entry : visualizers) {
      const std::string label = entry.name + " (" + entry.id + ")";
      if (ImGui::MenuItem(label.c_str())) app.add_visual_layer(entry.id);
    }
    ImGui::EndPopup();
  }
}

// The current first plane position, or the middle of the range.
double current_offset(const ParamValues& params, std::pair<double, double> range) {
  if (params.has("positions"))
    if (const auto* text = std::get_if<std::string>(&params.all().at("positions")); text && !text->empty()) {
      try {
        return std::stod(*text);
      } catch (const std::exception&) {
      }
    }
  return 0.5 * (range.first + range.second);
}

// "building..." beside a layer whose build runs; "not responding" and an
// Abandon button when it shows no progress.
void build_status(App& app, core::EntityId id) {
  const render::LayerBuildStatus status = app.layers.status(id);
  if (status.state == render::LayerBuildState::Idle) return;
  ImGui::SameLine();
  if (status.state == render::LayerBuildState::Building) {
    ImGui::TextDisabled("building...");
    return;
  }
  const std::string text =
      "not responding (" + std::to_string(status.silent.count() / 1000) + " s)";
  ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.35f, 1.0f), "%s", text.c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Abandon")) app.abandon_layer_build(id);
}

// True while the slider is held.
bool plane_sweep(App& app, const core::Entity& entity, const core::VisualLayerData& layer) {
  const auto range = render::plane_sweep_range(app.document, layer.parameters);
  if (!range) {
    ImGui::TextDisabled("no grid results to sweep through (Analysis > Run)");
    return false;
  }
  double offset = current_offset(layer.parameters, *range);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderScalar("##offset", ImGuiDataType_Double, &offset, &range->first, &range->second,
                          "offset %.2f m")) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g", offset);
    app.undo_stack.push(std::make_unique<core::SetParameterCommand>(entity.id, "positions", std::string(text)));
  }
  const bool held = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit()) app.undo_stack.break_merge();
  return held;
}

}  // namespace

void draw_visuals_panel(App& app) {
  try {
    add_layer_menu(app);
    ImGui::SameLine();
    if (ImGui::Button(app.worker.busy() ? "Solving..." : "Run analysis") && !app.worker.busy()) app.run_analysis();
    ImGui::Separator();
    const std::vector<core::EntityId> ids = app.document.ids(core::EntityKind::VisualLayer);
    if (ids.empty()) ImGui::TextDisabled("no visual layers");
    // A plane follows its slider from the grid; exact again when let go.
    bool sweeping = false;
    for (core::EntityId id : ids) {
      const core::Entity& entity = app.document.at(id);
      const auto& layer = std::get<core::VisualLayerData>(entity.data);
      ImGui::PushID(static_cast<int>(id));
      bool visible = layer.visible;
      if (ImGui::Checkbox("##visible", &visible))
        app.undo_stack.push(core::SetVisualLayerCommand::visible(id, visible));
      ImGui::SameLine();
      const std::string label = entity.name + "  (" + layer.plugin + ")";
      // Narrow while a build's status shows beside it.
      const bool idle = app.layers.status(id).state == render::LayerBuildState::Idle;
      const ImVec2 size(idle ? 0.0f : ImGui::CalcTextSize(label.c_str()).x, 0.0f);
      if (ImGui::Selectable(label.c_str(), app.selected == id, 0, size)) app.selected = id;
      build_status(app, id);
      if (app.selected == id && layer.plugin == "adit.visualizer.cutting_plane")
        sweeping = plane_sweep(app, entity, layer) || sweeping;
      ImGui::PopID();
    }
    app.layers.set_sweeping(sweeping);
  } catch (const std::exception& e) {
    app.log.error(e.what());  // a command refused the edit: nothing changed
  }
}

void draw_pick_panel(App& app) {
  const auto& hit = app.viewport.picked();
  if (!hit) return;
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  // Top right of the viewport, left of the colour bar.
  ImGui::SetNextWindowPos(ImVec2(screen->WorkPos.x + screen->WorkSize.x - 10.0f * ImGui::GetFontSize(),
                                 screen->WorkPos.y + 10.0f),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool open = true;
  if (ImGui::Begin("Picked point", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove)) {
    ImGui::Text("x %.3f  y %.3f  z %.3f", hit->position.x, hit->position.y, hit->position.z);
    if (hit->scalar)
      ImGui::Text("%s (interpolated): %.4g", hit->scalar_name.empty() ? "value" : hit->scalar_name.c_str(),
                  double(*hit->scalar));
    if (const auto& values = app.viewport.picked_values()) {
      ImGui::Separator();
      ImGui::TextDisabled("nearest vertex %zu of %s (%.3f m away)", values->vertex, values->surface.c_str(),
                          values->distance);
      for (const auto& [name, value] : values->values)
        if (name.find("_direction.") == std::string::npos)  // trend and plunge say it shorter
          ImGui::Text("%-16s %12.5g", name.c_str(), value);
    }
  }
  ImGui::End();
  if (!open) app.viewport.clear_pick();
}

}  // namespace adit::gui
