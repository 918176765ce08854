// Fixed layout (ImGui 1.86 has no docking): menu bar on top, document tree
// visual layers and properties on the left, log along the bottom, viewport in the rest.
#include "gui/app.h"
#include "gui/panels.h"

#include <imgui.h>

#include <algorithm>

namespace adit::gui {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings;

bool begin_panel(const char* name, ImVec2 pos, ImVec2 size, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  return ImGui::Begin(name, nullptr, kPanelFlags | extra);
}

}  // namespace

void draw_layout(App& app) {
  handle_shortcuts(app);
  draw_main_menu(app);

  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const ImVec2 origin = screen->WorkPos, size = screen->WorkSize;  // below the menu bar
  const float left = std::clamp(size.x * 0.24f, 240.0f, 360.0f);
  const float bottom = std::clamp(size.y * 0.2f, 110.0f, 220.0f);
  const float tree_height = (size.y - bottom) * 0.34f;
  const float visuals_height = (size.y - bottom) * 0.22f;

  if (begin_panel("Document", origin, ImVec2(left, tree_height))) draw_document_tree(app);
  ImGui::End();
  if (begin_panel("Visuals", ImVec2(origin.x, origin.y + tree_height), ImVec2(left, visuals_height)))
    draw_visuals_panel(app);
  ImGui::End();
  if (begin_panel("Properties", ImVec2(origin.x, origin.y + tree_height + visuals_height),
                  ImVec2(left, size.y - tree_height - visuals_height)))
    draw_properties(app);
  ImGui::End();
  if (begin_panel("Log", ImVec2(origin.x + left, origin.y + size.y - bottom), ImVec2(size.x - left, bottom)))
    draw_log_panel(app);
  ImGui::End();

  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  if (begin_panel("Viewport", ImVec2(origin.x + left, origin.y), ImVec2(size.x - left, size.y - bottom),
                  ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse))
    app.viewport.draw(app.document, app.layers, app.log);
  ImGui::End();
  ImGui::PopStyleVar(2);

  draw_pick_panel(app);
  draw_check_panel(app);
  draw_model_errors_window(app);
  draw_modelling_windows(app);
  draw_envelope_window(app);
  draw_line_query_window(app);
  draw_interpolate_window(app);
  draw_seismic_panel(app);
  draw_dialogs(app);
}

}  // namespace adit::gui
