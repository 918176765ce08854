// The Geometry menu's modelling items and their windows: New polyline
// (typed coordinates), Draw polyline on work plane (the tool's settings;
// the clicks go to the viewport), and Extrude / Skin / Face (a form built
// from the mesher's parameter descriptions). Every action is one undo step.
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/param_form.h"

#include "core/mesh/excavation_builder.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

namespace adit::gui {
namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.35f, 1.0f);

// Where a window first opens, from the top left (right_aligned: from the
// top right) of the screen below the menu bar.
void first_position(float x, float y, bool right_aligned = false) {
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const float left = right_aligned ? screen->WorkPos.x + screen->WorkSize.x - x : screen->WorkPos.x + x;
  ImGui::SetNextWindowPos(ImVec2(left, screen->WorkPos.y + y), ImGuiCond_FirstUseEver);
}

struct MesherAction {
  const char* label;
  const char* plugin;
};
constexpr MesherAction kMesherActions[] = {
    {"Extrude selected polyline sets...", "adit.mesher.extrusion"},
    {"Skin selected polyline sets...", "adit.mesher.skin"},
    {"Face selected polyline sets...", core::kFacerId},
};

void typed_polyline_window(App& app) {
  TypedPolylineForm& typed = app.modelling.typed;
  if (!typed.open) return;
  first_position(380, 40);
  ImGui::SetNextWindowSize(ImVec2(420, 420), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("New polyline", &typed.open)) {
    ImGui::End();
    return;
  }
  ImGui::InputText("name", &typed.name);
  ImGui::Checkbox("closed", &typed.closed);
  const core::Entity* into = app.document.find(typed.into);
  if (into && into->kind() == core::EntityKind::PolylineSet) {
    bool add = true;
    const std::string label = "add to set '" + into->name + "'";
    if (ImGui::Checkbox(label.c_str(), &add) && !add) typed.into = core::kNoEntity;
  } else {
    typed.into = core::kNoEntity;
  }
  ImGui::TextDisabled("One point a line: x y z  or  x, y, z  (# starts a comment)");
  ImGui::InputTextMultiline("##coordinates", &typed.text, ImVec2(-1.0f, ImGui::GetFontSize() * 12.0f));
  if (!typed.error.empty()) ImGui::TextColored(kErrorColour, "%s", typed.error.c_str());
  if (ImGui::Button("Create")) {
    const core::EntityId set = app.modelling.add_typed_polyline();
    if (set != core::kNoEntity) {
      app.selected = set;
      app.viewport.request_fit();
      typed.open = false;
      typed.text.clear();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) typed.open = false;
  ImGui::End();
}

void draw_tool_window(App& app) {
  if (!app.modelling.draw_window_open) return;
  WorkPlaneTool& tool = app.modelling.tool;
  first_position(350, 10, true);
  ImGui::SetNextWindowSize(ImVec2(340, 300), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Draw on work plane", &app.modelling.draw_window_open)) {
    ImGui::End();
    return;
  }
  WorkPlaneSettings& s = tool.settings;
  if (ImGui::BeginCombo("work plane", plane_kind_name(s.kind))) {
    for (PlaneKind kind : {PlaneKind::Plan, PlaneKind::NorthSouth, PlaneKind::EastWest, PlaneKind::PointNormal})
      if (ImGui::Selectable(plane_kind_name(kind), kind == s.kind)) s.kind = kind;
    ImGui::EndCombo();
  }
  if (s.kind == PlaneKind::PointNormal) {
    ImGui::InputScalarN("point", ImGuiDataType_Double, &s.point.x, 3, nullptr, nullptr, "%.3f");
    Vec3 normal = s.normal;
    // A zero normal is not taken: the plane keeps the last valid one.
    if (ImGui::InputScalarN("normal", ImGuiDataType_Double, &normal.x, 3, nullptr, nullptr, "%.3f") &&
        dot(normal, normal) > 0 && std::isfinite(dot(normal, normal)))
      s.normal = normal;
  } else {
    ImGui::InputDouble(plane_offset_name(s.kind), &s.offset, 1.0, 10.0, "%.3f m");
  }
  if (ImGui::Button("through the camera target")) {
    const Vec3 target = app.viewport.target();
    const Vec3 enu = adit::to_enu(app.document.settings().axes, target);
    s.offset = s.kind == PlaneKind::Plan ? enu.z : s.kind == PlaneKind::NorthSouth ? enu.x : enu.y;
    s.point = target;
  }
  ImGui::InputDouble("grid spacing", &s.spacing, 0.5, 5.0, "%.3f m");
  s.spacing = std::max(s.spacing, 1e-3);
  ImGui::Checkbox("snap to grid", &s.snap);
  ImGui::SameLine();
  ImGui::Checkbox("show grid", &tool.show_grid);
  ImGui::Checkbox("snap to vertices", &s.snap_to_vertices);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Clicks near an existing polyline vertex land exactly on it");
  ImGui::Separator();
  const core::Entity* target = app.document.find(tool.target_set());
  if (target && target->kind() == core::EntityKind::PolylineSet) {
    bool add = true;
    const std::string label = "add to set '" + target->name + "'";
    if (ImGui::Checkbox(label.c_str(), &add) && !add) tool.set_target_set(core::kNoEntity);
  } else {
    ImGui::InputText("name", &tool.name);
  }
  ImGui::Checkbox("closed", &tool.closed);
  if (!tool.drawing()) {
    if (ImGui::Button("Start drawing")) tool.start();
    ImGui::TextDisabled("Then click in the viewport to add vertices.");
  } else {
    ImGui::Text("%zu vertices", tool.points().size());
    if (ImGui::Button("Finish")) {
      try {
        app.selected = tool.finish(app.undo_stack, app.document);
      } catch (const std::exception& e) {
        app.log.error(e.what());
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) tool.cancel();
    ImGui::TextWrapped("Click: add a vertex. Enter or double click: finish. Backspace: remove the last. "
                       "Esc: cancel. Right drag pans, the wheel zooms.");
  }
  ImGui::End();
}

std::string entity_name(const App& app, core::EntityId id) {
  const core::Entity* e = app.document.find(id);
  return e ? e->name : "(removed)";
}

void recipe_inputs(App& app, RecipeForm& form) {
  ImGui::TextUnformatted("Inputs, in order:");
  int remove = -1, raise = -1;
  for (std::size_t i = 0; i < form.inputs.size(); ++i) {
    ImGui::PushID(int(i));
    ImGui::BulletText("%zu. %s", i + 1, entity_name(app, form.inputs[i]).c_str());
    ImGui::SameLine();
    if (i > 0 && ImGui::SmallButton("up")) raise = int(i);
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = int(i);
    ImGui::PopID();
  }
  if (raise > 0) std::swap(form.inputs[raise], form.inputs[raise - 1]);
  if (remove >= 0) form.inputs.erase(form.inputs.begin() + remove);
  if (ImGui::BeginCombo("add input", "polyline set...")) {
    for (core::EntityId id : app.document.ids(core::EntityKind::PolylineSet))
      if (ImGui::Selectable(app.document.at(id).name.c_str())) form.inputs.push_back(id);
    ImGui::EndCombo();
  }
}

void recipe_target(App& app, RecipeForm& form) {
  const std::string current = form.excavation == core::kNoEntity ? "(new excavation)" : entity_name(app, form.excavation);
  if (ImGui::BeginCombo("excavation", current.c_str())) {
    if (ImGui::Selectable("(new excavation)", form.excavation == core::kNoEntity)) form.excavation = core::kNoEntity;
    for (core::EntityId id : app.document.ids(core::EntityKind::Excavation)) {
      const auto& data = std::get<core::ExcavationData>(app.document.at(id).data);
      if (!data.surface_file.empty()) continue;  // read from a file: takes no parts
      if (ImGui::Selectable(app.document.at(id).name.c_str(), id == form.excavation)) form.excavation = id;
    }
    ImGui::EndCombo();
  }
  if (form.excavation == core::kNoEntity) ImGui::InputText("new name", &form.new_excavation);
}

void recipe_window(App& app) {
  RecipeForm& form = app.modelling.form;
  if (!form.open) return;
  const core::ComponentEntry* entry = app.registry.find(form.plugin);
  const std::string title = core::recipe_verb(form.plugin) + "###recipe";
  first_position(330, 40);
  ImGui::SetNextWindowSize(ImVec2(440, 480), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(title.c_str(), &form.open)) {
    ImGui::End();
    return;
  }
  if (!entry) {
    ImGui::TextColored(kErrorColour, "the mesher '%s' is not loaded (Plugins > List)", form.plugin.c_str());
    ImGui::End();
    return;
  }
  ImGui::TextDisabled("%s (%s)", entry->name.c_str(), entry->id.c_str());
  if (ImGui::CollapsingHeader("What it does")) ImGui::TextWrapped("%s", entry->description.c_str());
  recipe_inputs(app, form);
  ImGui::Separator();
  recipe_target(app, form);
  if (app.modelling.can_close_ends()) {
    ImGui::Checkbox("close the ends with faces", &form.close_ends);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Adds a face part at each end on the extrusion's open boundary, so the ends follow later edits.");
  }
  ImGui::Separator();
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.0f);
  if (auto edit = param_form(entry->parameters, form.values)) form.values.set(edit->name, edit->value);
  ImGui::PopItemWidth();
  ImGui::Separator();
  if (!form.error.empty()) ImGui::TextColored(kErrorColour, "%s", form.error.c_str());
  if (ImGui::Button(core::recipe_verb(form.plugin).c_str())) {
    const core::CreatedPart created = app.modelling.create_part();
    if (created.part != core::kNoEntity) {
      app.selected = created.excavation;
      app.viewport.request_fit();
      form.open = false;
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) form.open = false;
  ImGui::End();
}

}  // namespace

void draw_modelling_menu_items(App& app) {
  if (ImGui::MenuItem("New polyline...")) {
    app.modelling.typed.open = true;
    app.modelling.typed.error.clear();
    const core::Entity* selected = app.document.find(app.selected);
    app.modelling.typed.into =
        selected && selected->kind() == core::EntityKind::PolylineSet ? selected->id : core::kNoEntity;
  }
  if (ImGui::MenuItem("Draw polyline on work plane...")) {
    app.modelling.draw_window_open = true;
    if (!app.modelling.tool.drawing()) app.modelling.tool.start();
  }
  ImGui::Separator();
  const bool has_sets = !app.document.ids(core::EntityKind::PolylineSet).empty();
  for (const MesherAction& action : kMesherActions)
    if (ImGui::MenuItem(action.label, nullptr, false, has_sets && app.registry.find(action.plugin)))
      app.modelling.open_recipe_form(action.plugin, app.selected);
}

void draw_modelling_windows(App& app) {
  typed_polyline_window(app);
  draw_tool_window(app);
  recipe_window(app);
}

}  // namespace adit::gui
