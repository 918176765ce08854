#include "gui/script_settings.h"

#include "core/document/commands.h"
#include "core/document/document_model.h"
#include "core/model/grid_lattice.h"
#include "core/model/json_override.h"
#include "core/model/model_file.h"
#include "gui/app.h"

#include <adit/error.h>

#include <filesystem>
#include <memory>

namespace adit::gui {
namespace {

// Pushes a SetParameterCommand for each parameter whose value differs.
void set_changed_parameters(App& app, core::EntityId target, const ParamValues& now, const ParamValues& wanted) {
  for (const auto& [name, value] : wanted.all()) {
    const auto old = now.all().find(name);
    if (old == now.all().end() || !(old->second == value))
      app.undo_stack.push(std::make_unique<core::SetParameterCommand>(target, name, value));
  }
}

// Grids by entity, in the order model_from_document lists them.
void set_grids(App& app, const std::vector<core::GridSpec>& now, const std::vector<core::GridSpec>& wanted,
               const std::string& key) {
  if (wanted.size() != now.size()) throw Error("set " + key + ": a script changes grids, it does not add or remove them");
  const std::vector<core::EntityId> ids = app.document.ids(core::EntityKind::Grid);
  for (std::size_t i = 0; i < wanted.size() && i < ids.size(); ++i) {
    if (wanted[i] == now[i]) continue;
    if (wanted[i].name != now[i].name)
      app.undo_stack.push(std::make_unique<core::RenameEntityCommand>(ids[i], wanted[i].name));
    core::GridSpec spec = wanted[i];
    app.undo_stack.push(std::make_unique<core::SetEntityDataCommand>(ids[i], core::GridData{spec, core::make_grid(spec)},
                                                                     "Edit grid"));
  }
}

void set_visuals(App& app, const std::vector<core::VisualSpec>& now, const std::vector<core::VisualSpec>& wanted,
                 const std::string& key) {
  if (wanted.size() != now.size())
    throw Error("set " + key + ": a script changes visuals, it does not add or remove them (use layer)");
  const std::vector<core::EntityId> ids = core::saved_visual_layers(app.document);
  for (std::size_t i = 0; i < wanted.size() && i < ids.size(); ++i) {
    if (wanted[i].plugin != now[i].plugin)
      throw Error("set " + key + ": a layer's plugin is not changed by a script (remove it and add another)");
    if (wanted[i].name != now[i].name)
      app.undo_stack.push(std::make_unique<core::RenameEntityCommand>(ids[i], wanted[i].name));
    set_changed_parameters(app, ids[i], now[i].parameters, wanted[i].parameters);
    if (wanted[i].visible != now[i].visible)
      app.undo_stack.push(core::SetVisualLayerCommand::visible(ids[i], wanted[i].visible));
  }
}

}  // namespace

void set_model_value(App& app, const std::string& assignment) {
  const std::string key = assignment.substr(0, assignment.find('='));
  // Through the model file's own reader, so every range and rule it checks
  // holds here too.
  const std::string folder = app.path.empty()
                                 ? std::filesystem::current_path().string()
                                 : std::filesystem::path(app.path).parent_path().string();
  core::ModelJson json = core::model_to_json(core::model_from_document(app.document), folder);
  // The document as the reader gives it back, so only the assignment differs.
  core::ModelDiagnostics unchanged;
  const core::Model before = core::model_from_json(json, folder, false, unchanged);
  core::apply_override(json, assignment);
  core::ModelDiagnostics diagnostics;
  const core::Model model = core::model_from_json(json, folder, false, diagnostics);
  if (!diagnostics.errors.empty())
    throw Error("set " + assignment + ": " + diagnostics.errors.front());

  // What a script may change; anything else is refused before any edit.
  core::Model rest = model;
  rest.material = before.material;
  rest.field_stress = before.field_stress;
  rest.analysis.parameters = before.analysis.parameters;
  rest.grids = before.grids;
  rest.visuals = before.visuals;
  if (!(rest == before))
    throw Error("set " + key +
                ": a script sets material.*, field_stress.*, analysis.parameters.*, grids[i].* and "
                "visuals[i].* values (edit others in the properties panel or the model file)");

  app.undo_stack.begin_macro("set " + key);
  try {
    const core::DocumentSettings& now = app.document.settings();
    if (!(model.material == now.material))
      app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(model.material));
    if (!(model.field_stress == now.field_stress))
      app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(model.field_stress));
    set_changed_parameters(app, core::kNoEntity, before.analysis.parameters, model.analysis.parameters);
    set_grids(app, before.grids, model.grids, key);
    set_visuals(app, before.visuals, model.visuals, key);
  } catch (...) {
    app.undo_stack.end_macro();
    throw;
  }
  app.undo_stack.end_macro();
}

}  // namespace adit::gui
