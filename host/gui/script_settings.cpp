#include "gui/script_settings.h"

#include "core/document/commands.h"
#include "core/document/document_model.h"
#include "core/model/json_override.h"
#include "core/model/model_file.h"
#include "gui/app.h"

#include <adit/error.h>

#include <filesystem>
#include <memory>

namespace adit::gui {

void set_model_value(App& app, const std::string& assignment) {
  const std::string key = assignment.substr(0, assignment.find('='));
  if (key.rfind("material.", 0) != 0 && key.rfind("field_stress.", 0) != 0)
    throw Error("set " + key +
                ": a script sets material.* and field_stress.* values (edit others in the "
                "properties panel or the model file)");
  // Through the model file's own reader, so every range and rule it checks
  // holds here too.
  const std::string folder = app.path.empty()
                                 ? std::filesystem::current_path().string()
                                 : std::filesystem::path(app.path).parent_path().string();
  core::ModelJson json = core::model_to_json(core::model_from_document(app.document), folder);
  core::apply_override(json, assignment);
  core::ModelDiagnostics diagnostics;
  const core::Model model = core::model_from_json(json, folder, false, diagnostics);
  if (!diagnostics.errors.empty())
    throw Error("set " + assignment + ": " + diagnostics.errors.front());
  const core::DocumentSettings& now = app.document.settings();
  if (!(model.material == now.material))
    app.undo_stack.push(std::make_unique<core::SetMaterialCommand>(model.material));
  if (!(model.field_stress == now.field_stress))
    app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(model.field_stress));
}

}  // namespace adit::gui
