// The properties of the selection. Entities that run a plugin (surface
// parts, datasets, visual layers) get a form built from the plugin's
// parameter descriptions; with nothing selected, the model settings
// (material, field stress, solver parameters). Every edit is a command.
#include "gui/app.h"
#include "gui/panels.h"
#include "gui/param_form.h"

#include "core/document/commands.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace adit::gui {
namespace {

// One shared form for a plugin's parameters; edits become SetParameterCommands.
void plugin_parameters(App& app, core::EntityId target, const std::string& plugin_id,
                       const ParamValues& values) {
  if (plugin_id.empty()) return;
  const core::ComponentEntry* entry = app.registry.find(plugin_id);
  if (!entry) {
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "plugin '%s' is not loaded", plugin_id.c_str());
    return;
  }
  ImGui::TextDisabled("%s (%s)", entry->name.c_str(), entry->id.c_str());
  if (entry->parameters.empty()) {
    ImGui::TextDisabled("no parameters");
    return;
  }
  if (auto edit = param_form(entry->parameters, values)) {
    app.undo_stack.push(std::make_unique<core::SetParameterCommand>(target, edit->name, edit->value));
    if (edit->finished) app.undo_stack.break_merge();
  }
}

void rename_field(App& app, const core::Entity& entity) {
  std::string name = entity.name;
  if (ImGui::InputText("name", &name, ImGuiInputTextFlags_EnterReturnsTrue) && !name.empty() &&
      name != entity.name)
    app.undo_stack.push(std::make_unique<core::RenameEntityCommand>(entity.id, name));
}

void drag_double(const char* label, double& value, float speed, double lo, double hi, const char* format,
                 bool& changed, bool& finished) {
  changed |= ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &lo, &hi, format,
                               ImGuiSliderFlags_AlwaysClamp);
  finished |= ImGui::IsItemDeactivatedAfterEdit();
}

void model_settings(App& app) {
  const core::DocumentSettings& settings = app.document.settings();
  ImGui::TextDisabled("units: %s, %s", settings.units.length.c_str(), settings.units.stress.c_str());
  if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) {
    core::MaterialSpec material = settings.material;
    bool changed = false, finished = false;
    drag_double("E", material.E, 100.0f, 1.0, 1e7, "%.0f MPa", changed, finished);
    drag_double("nu", material.nu, 0.002f, 0.0, 0.499, "%.3f", changed, finished);
    if (changed) app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(material));
    if (finished) app.undo_stack.break_merge();
  }
  if (ImGui::CollapsingHeader("Failure criterion", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushID("criterion");
    draw_criterion_settings(app);
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Field stress", ImGuiTreeNodeFlags_DefaultOpen)) {
    core::FieldStressSpec stress = settings.field_stress;
    if (stress.form == core::FieldStressSpec::Form::Components) {
      static const char* names[6] = {"sxx", "syy", "szz", "sxy", "syz", "szx"};
      bool changed = false, finished = false;
      for (int i = 0; i < 6; ++i)
        drag_double(names[i], stress.components[i], 0.1f, -1e4, 1e4, "%.2f MPa", changed, finished);
      if (changed) app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(stress));
      if (finished) app.undo_stack.break_merge();
    } else {
      static const char* names[3] = {"sigma1", "sigma2", "sigma3"};
      bool changed = false, finished = false;
      for (int i = 0; i < 3; ++i) {
        ImGui::PushID(i);
        ImGui::TextUnformatted(names[i]);
        drag_double("magnitude", stress.principal[i].magnitude, 0.1f, -1e4, 1e4, "%.2f MPa", changed, finished);
        drag_double("trend", stress.principal[i].trend, 0.5f, 0.0, 360.0, "%.1f deg", changed, finished);
        drag_double("plunge", stress.principal[i].plunge, 0.5f, -90.0, 90.0, "%.1f deg", changed, finished);
        ImGui::PopID();
      }
      if (changed) app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(stress));
      if (finished) app.undo_stack.break_merge();
    }
  }
  const std::string& solver = settings.analysis.solver;
  if (!solver.empty() && ImGui::CollapsingHeader("Analysis", ImGuiTreeNodeFlags_DefaultOpen))
    plugin_parameters(app, core::kNoEntity, solver, settings.analysis.parameters);
}

void entity_properties(App& app, const core::Entity& entity) {
  ImGui::TextDisabled("%s #%llu", core::entity_kind_name(entity.kind()),
                      static_cast<unsigned long long>(entity.id));
  rename_field(app, entity);
  ImGui::Separator();
  if (const auto* e = std::get_if<core::ExcavationData>(&entity.data)) {
    if (!e->surface_file.empty()) ImGui::TextWrapped("surface file: %s", e->surface_file.c_str());
    ImGui::Text("%zu vertices, %zu triangles", e->mesh.vertices.size(), e->mesh.triangles.size());
    ImGui::Text("%zu parts", e->parts.size());
  } else if (const auto* part = std::get_if<core::SurfacePartData>(&entity.data)) {
    ImGui::Text("%zu triangles", part->surface.triangles.size());
    plugin_parameters(app, entity.id, part->plugin, part->parameters);
  } else if (const auto* lines = std::get_if<core::PolylineSetData>(&entity.data)) {
    std::size_t points = 0;
    for (const Polyline& p : lines->polylines) points += p.points.size();
    ImGui::Text("%zu polylines, %zu points", lines->polylines.size(), points);
    draw_polyline_editor(app, entity);  // polyline_editor.cpp
  } else if (const auto* grid = std::get_if<core::GridData>(&entity.data)) {
    const core::GridSpec& g = grid->spec;
    ImGui::Text("origin %.2f, %.2f, %.2f", g.origin.x, g.origin.y, g.origin.z);
    ImGui::Text("size %.2f x %.2f x %.2f m", g.size.x, g.size.y, g.size.z);
    ImGui::Text("cells %d x %d x %d", g.cells[0], g.cells[1], g.cells[2]);
  } else if (const auto* dataset = std::get_if<core::DatasetData>(&entity.data)) {
    if (!dataset->source_file.empty()) ImGui::TextWrapped("file: %s", dataset->source_file.c_str());
    ImGui::Text("%zu surfaces, %zu grids, %zu point sets", dataset->surfaces.size(), dataset->grids.size(),
                dataset->point_sets.size());
    plugin_parameters(app, entity.id, dataset->importer, dataset->parameters);
  } else if (const auto* layer = std::get_if<core::VisualLayerData>(&entity.data)) {
    bool visible = layer->visible;
    if (ImGui::Checkbox("visible", &visible))
      app.undo_stack.push(core::SetVisualLayerCommand::visible(entity.id, visible));
    plugin_parameters(app, entity.id, layer->plugin, layer->parameters);
  }
  ImGui::Spacing();
  if (ImGui::Button("Delete")) {
    app.undo_stack.push(std::make_unique<core::RemoveEntityCommand>(entity.id));
    app.selected = core::kNoEntity;
  }
}

}  // namespace

void draw_properties(App& app) {
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 6.0f);
  try {
    if (const core::Entity* entity = app.document.find(app.selected))
      entity_properties(app, *entity);
    else
      model_settings(app);
  } catch (const std::exception& e) {
    // A command refused the edit: the document is unchanged.
    app.log.error(e.what());
  }
  ImGui::PopItemWidth();
}

}  // namespace adit::gui
