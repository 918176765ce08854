// The main menu bar and the keyboard shortcuts.
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/view_along.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <filesystem>

namespace adit::gui {
namespace {

bool plugins_window_open = false;

void file_menu(App& app) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("New")) app.unless_unsaved([&app] { app.new_document(); });
  if (ImGui::MenuItem("Open...", "Ctrl+O")) {
    app.dialog = Dialog::Open;
    app.dialog_path.clear();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S")) app.save();
  if (ImGui::MenuItem("Save As...")) {
    app.dialog = Dialog::SaveAs;
    app.dialog_path = app.path.empty() ? "model.adit" : app.path;
  }
  if (ImGui::BeginMenu("Recent", !app.recent.paths().empty())) {
    for (const std::string& p : app.recent.paths())
      if (ImGui::MenuItem(p.c_str())) app.unless_unsaved([&app, p] { app.open(p); });
    ImGui::Separator();
    if (ImGui::MenuItem("Clear list")) app.recent.clear();
    ImGui::EndMenu();
  }
  ImGui::Separator();
  if (ImGui::MenuItem("Import...")) {
    app.dialog = Dialog::Import;
    app.dialog_path.clear();
  }
  ImGui::Separator();
  if (ImGui::MenuItem("Export results...", nullptr, false, app.has_solution())) {
    app.dialog = Dialog::ExportResults;
    app.dialog_path = app.path.empty() ? "results" : std::filesystem::path(app.path).replace_extension(".export").string();
  }
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) app.request_quit();
  ImGui::EndMenu();
}

void edit_menu(App& app) {
  if (!ImGui::BeginMenu("Edit")) return;
  const std::string undo = "Undo " + app.undo_stack.undo_text();
  const std::string redo = "Redo " + app.undo_stack.redo_text();
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, app.undo_stack.can_undo())) app.undo();
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, app.undo_stack.can_redo())) app.redo();
  ImGui::EndMenu();
}

void view_menu(App& app) {
  if (!ImGui::BeginMenu("View")) return;
  // Plan and the horizontal views are orthographic, iso perspective.
  for (std::size_t k = 0; k < render::all_views().size(); ++k) {
    const render::ViewPreset preset = render::all_views()[k];
    std::string name = render::view_name(preset);
    name[0] = char(std::toupper(static_cast<unsigned char>(name[0])));
    if (ImGui::MenuItem(name.c_str(), std::to_string(k + 1).c_str())) app.viewport.set_view(preset);
  }
  const bool plane_selected = app.selected != core::kNoEntity && app.document.contains(app.selected) &&
                              app.document.at(app.selected).kind() == core::EntityKind::VisualLayer &&
                              cutting_plane_normal(std::get<core::VisualLayerData>(app.document.at(app.selected).data));
  if (ImGui::MenuItem("Along cutting plane", "V", false, plane_selected)) view_along_cutting_plane(app, "");
  ImGui::Separator();
  bool orthographic = app.viewport.camera().orthographic();
  if (ImGui::MenuItem("Orthographic", "O", &orthographic))
    app.viewport.set_projection(orthographic ? render::Projection::Orthographic : render::Projection::Perspective);
  bool scale_bar = app.viewport.scale_bar();
  if (ImGui::MenuItem("Scale bar (orthographic views)", nullptr, &scale_bar)) app.viewport.set_scale_bar(scale_bar);
  if (ImGui::MenuItem("Fit", "F")) app.viewport.request_fit();
  if (ImGui::MenuItem("Save picture...")) {
    app.dialog = Dialog::SavePicture;
    app.dialog_path = app.path.empty() ? "picture.png" : std::filesystem::path(app.path).replace_extension(".png").string();
  }
  bool wire = app.viewport.wireframe();
  if (ImGui::MenuItem("Wireframe", "W", &wire)) app.viewport.set_wireframe(wire);
  bool smooth = app.viewport.smooth_while_moving();
  if (ImGui::MenuItem("Smooth edges while moving", nullptr, &smooth)) app.viewport.set_smooth_while_moving(smooth);
  if (ImGui::BeginMenu("Colour map")) {
    for (render::ColourMapId id : render::all_colour_maps()) {
      const bool current = app.viewport.options().colour_map == id;
      if (ImGui::MenuItem(render::colour_map(id).name, nullptr, current)) {
        app.viewport.options().colour_map = id;
        app.viewport.scene_changed();
      }
    }
    ImGui::EndMenu();
  }
  draw_quality_menu(app);
  ImGui::EndMenu();
}

// Mesh checks (check_panel.cpp); other Geometry items may join this menu.
void geometry_check_menu(App& app) {
  if (!ImGui::BeginMenu("Geometry")) return;
  draw_modelling_menu_items(app);  // modelling_panel.cpp
  ImGui::Separator();
  draw_check_menu_items(app);
  ImGui::EndMenu();
}

void analysis_menu(App& app) {
  if (!ImGui::BeginMenu("Analysis")) return;
  const bool busy = app.worker.busy();
  if (ImGui::MenuItem("Run", "F5", false, !busy)) app.run_analysis();
  if (ImGui::MenuItem("Cancel", nullptr, false, busy)) app.worker.cancel();
  if (ImGui::MenuItem("Clear results", nullptr, false, !busy && app.has_solution())) app.clear_results();
  ImGui::MenuItem("Line query", nullptr, &app.line_query.open);
  ImGui::MenuItem("Interpolate...", nullptr, &app.interpolate.open);
  if (ImGui::MenuItem("Model errors", nullptr, false, !app.model_errors.empty())) app.show_model_errors = true;
  ImGui::EndMenu();
}

void plugins_menu(App& app) {
  if (!ImGui::BeginMenu("Plugins")) return;
  if (ImGui::MenuItem("List...")) plugins_window_open = true;
  if (ImGui::MenuItem("Rescan")) app.rescan_plugins();
  ImGui::EndMenu();
}

void help_menu() {
  if (!ImGui::BeginMenu("Help")) return;
  if (ImGui::MenuItem("Keyboard shortcuts")) open_help(HelpTopic::Shortcuts);
  if (ImGui::MenuItem("Scripting")) open_help(HelpTopic::Scripting);
  ImGui::EndMenu();
}

}  // namespace

void draw_main_menu(App& app) {
  if (ImGui::BeginMainMenuBar()) {
    file_menu(app);
    edit_menu(app);
    view_menu(app);
    geometry_check_menu(app);
    analysis_menu(app);
    plugins_menu(app);
    help_menu();
    ImGui::EndMainMenuBar();
  }
  if (plugins_window_open) draw_plugins_window(app, &plugins_window_open);
  draw_help_windows();
}

void handle_shortcuts(App& app) {
  ImGuiIO& io = ImGui::GetIO();
  if (app.dialog != Dialog::None) return;
  // ImGui 1.86's GLFW backend indexes keys by GLFW key code, which for
  // letters is the upper-case ASCII code.
  auto pressed = [](char letter) { return ImGui::IsKeyPressed(letter, false); };
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl && !io.WantTextInput) {
    if (pressed('Z') && shift) app.redo();
    else if (pressed('Z')) app.undo();
    if (pressed('Y')) app.redo();
  }
  if (ctrl) {
    if (pressed('S')) app.save();
    if (pressed('O')) {
      app.dialog = Dialog::Open;
      app.dialog_path.clear();
    }
    if (pressed('Q')) app.request_quit();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F5, false) && !app.worker.busy()) app.run_analysis();
  if (ctrl && pressed('K') && !app.worker.busy()) app.run_mesh_check();
  if (!ctrl && !io.WantTextInput && pressed('W'))
    app.viewport.set_wireframe(!app.viewport.wireframe());
  if (!ctrl && !io.WantTextInput && pressed('O'))
    app.viewport.set_projection(app.viewport.camera().orthographic() ? render::Projection::Perspective
                                                                     : render::Projection::Orthographic);
  // Number keys: the view presets (1 plan, 2 north, 3 east, 4 south, 5 west, 6 iso).
  for (int k = 0; !ctrl && !io.WantTextInput && k < int(render::all_views().size()); ++k)
    if (pressed(char('1' + k))) app.viewport.set_view(render::all_views()[std::size_t(k)]);
  if (!ctrl && !io.WantTextInput && pressed('V')) {
    try {
      view_along_cutting_plane(app, "");
    } catch (const std::exception& e) {
      app.log.warning(e.what());
    }
  }
}

}  // namespace adit::gui
