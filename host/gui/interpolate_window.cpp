// The Analysis > Interpolate window (interpolate_form.h): the samples (a
// dataset and one of its scalars, or a CSV file and a column), the
// interpolator and its parameters (param_form), the grid (the samples' box
// by default), Run on the worker with its progress and Cancel, and the
// dataset the last run wrote.
#include "core/interpolation/grid_interpolation.h"
#include "gui/app.h"
#include "gui/interpolate_form.h"
#include "gui/panels.h"
#include "gui/param_form.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace adit::gui {
namespace {

bool combo(const char* label, std::string& value, const std::vector<std::string>& items) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& item : items)
      if (ImGui::Selectable(item.c_str(), item == value)) {
        changed = item != value;
        value = item;
      }
    ImGui::EndCombo();
  }
  return changed;
}

void source_rows(App& app, InterpolateForm& form) {
  const float em = ImGui::GetFontSize();
  int from_csv = form.from_csv ? 1 : 0;
  ImGui::RadioButton("dataset", &from_csv, 0);
  ImGui::SameLine();
  ImGui::RadioButton("CSV file", &from_csv, 1);
  form.from_csv = from_csv == 1;
  ImGui::SetNextItemWidth(22 * em);
  if (form.from_csv) {
    ImGui::InputTextWithHint("samples", "points.csv (x, y, z and the field's column)",
                             &form.csv_path);
    ImGui::SetNextItemWidth(22 * em);
    ImGui::InputTextWithHint("field", "the column's name", &form.field);
    return;
  }
  const std::vector<std::string> datasets = interpolable_datasets(app.document);
  if (form.dataset.empty() && !datasets.empty()) form.dataset = datasets.front();
  if (combo("samples", form.dataset, datasets)) form.grid_set = false;
  const std::vector<std::string> fields = interpolable_fields(app.document, form.dataset);
  if (std::find(fields.begin(), fields.end(), form.field) == fields.end())
    form.field = fields.empty() ? "" : fields.front();
  ImGui::SetNextItemWidth(22 * em);
  combo("field", form.field, fields);
  if (datasets.empty())
    ImGui::TextDisabled("No dataset with points and values: import one, or use a CSV file.");
}

void plugin_rows(App& app, InterpolateForm& form) {
  const std::vector<core::ComponentEntry> plugins = app.registry.components(Kind::Interpolator);
  if (plugins.empty()) {
    ImGui::TextDisabled("No interpolator plugin is loaded (Plugins > List).");
    return;
  }
  if (form.plugin.empty()) form.plugin = plugins.front().id;
  const core::ComponentEntry* entry = app.registry.find(form.plugin);
  ImGui::SetNextItemWidth(22 * ImGui::GetFontSize());
  if (ImGui::BeginCombo("interpolator", entry ? entry->name.c_str() : form.plugin.c_str())) {
    for (const core::ComponentEntry& p : plugins)
      if (ImGui::Selectable(p.name.c_str(), p.id == form.plugin) && p.id != form.plugin) {
        form.plugin = p.id;
        form.parameters = {};  // another plugin's parameters do not carry over
      }
    ImGui::EndCombo();
  }
  entry = app.registry.find(form.plugin);
  if (!entry) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
  ImGui::TextDisabled("%s", entry->description.c_str());
  ImGui::PopTextWrapPos();
  if (const std::optional<ParamEdit> edit = param_form(entry->parameters, form.parameters))
    form.parameters.set(edit->name, edit->value);
}

void grid_rows(App& app, InterpolateForm& form) {
  const float em = ImGui::GetFontSize();
  if (!form.grid_set) {
    try {
      form.grid = core::grid_around(form_samples(app.document, form).points, 32);
      form.grid_set = true;
    } catch (const std::exception&) {
      // No samples yet: the rows show the last grid until there are.
    }
  }
  double origin[3] = {form.grid.origin.x, form.grid.origin.y, form.grid.origin.z};
  double size[3] = {form.grid.size.x, form.grid.size.y, form.grid.size.z};
  int cells[3] = {form.grid.cells[0], form.grid.cells[1], form.grid.cells[2]};
  ImGui::SetNextItemWidth(22 * em);
  bool changed =
      ImGui::InputScalarN("origin (m)", ImGuiDataType_Double, origin, 3, nullptr, nullptr, "%.3f");
  ImGui::SetNextItemWidth(22 * em);
  changed |=
      ImGui::InputScalarN("size (m)", ImGuiDataType_Double, size, 3, nullptr, nullptr, "%.3f");
  ImGui::SetNextItemWidth(22 * em);
  changed |= ImGui::InputInt3("cells", cells);
  if (changed) {
    form.grid.origin = {origin[0], origin[1], origin[2]};
    form.grid.size = {size[0], size[1], size[2]};
    for (int a = 0; a < 3; ++a) form.grid.cells[a] = std::max(0, cells[a]);
    form.grid_set = true;
  }
  if (ImGui::Button("From the samples")) form.grid_set = false;
  ImGui::SameLine();
  ImGui::TextDisabled("a flat axis: size 0 and 0 cells");
}

void heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextDisabled("%s", text);
  ImGui::Separator();
}

}  // namespace

void draw_interpolate_window(App& app) {
  InterpolateForm& form = app.interpolate;
  if (!form.open) return;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize({36 * em, 35 * em}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Interpolate", &form.open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  heading("Samples");
  source_rows(app, form);
  heading("Interpolator");
  plugin_rows(app, form);
  heading("Grid");
  grid_rows(app, form);
  ImGui::Separator();
  ImGui::SetNextItemWidth(22 * em);
  ImGui::InputTextWithHint("result", interpolation_result_name(form).c_str(), &form.result_name);
  const bool busy = app.worker.busy();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Run")) start_interpolation(app);
  ImGui::EndDisabled();
  if (busy) {
    ImGui::SameLine();
    ImGui::ProgressBar(app.worker.fraction(), ImVec2(14 * em, 0), app.worker.stage().c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) app.worker.cancel();
  }
  if (!form.error.empty()) {
    ImGui::PushTextWrapPos(30 * em);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", form.error.c_str());
    ImGui::PopTextWrapPos();
  } else if (!form.last_result.empty()) {
    ImGui::TextDisabled("last result: dataset '%s'", form.last_result.c_str());
  }
  ImGui::End();
}

}  // namespace adit::gui
