#include "core/model/model_plugin_check.h"

#include "core/model/param_json.h"
#include "core/strength/material_strength.h"

#include <adit/error.h>
#include <adit/parameter_reading.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace adit::core {
namespace {

// A dataset file the host reads itself, with no importer: VTK image data
// (render/dataset_import.h).
bool host_reads(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".vti";
}

std::string key(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}
std::string item(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

// value[name] when value is an object holding a string there, else "".
std::string text_at(const ModelJson& value, const char* name) {
  if (!value.is_object() || !value.contains(name) || !value[name].is_string()) return {};
  return value[name].get<std::string>();
}

// The object's list `name`, or an empty list.
const ModelJson& list_at(const ModelJson& value, const char* name) {
  static const ModelJson empty = ModelJson::array();
  if (!value.is_object() || !value.contains(name) || !value[name].is_array()) return empty;
  return value[name];
}

class PluginCheck {
 public:
  PluginCheck(const std::vector<ComponentEntry>& components, ModelDiagnostics& diagnostics)
      : components_(components), diagnostics_(diagnostics) {}

  // The component of that kind and id, or nullptr after an error at `path`.
  const ComponentEntry* component(Kind kind, const std::string& id, const std::string& path) {
    if (id.empty()) return nullptr;  // missing or empty: the model reader reports it
    std::string available;
    for (const ComponentEntry& e : components_) {
      if (e.kind != kind) continue;
      if (e.id == id) return &e;
      available += (available.empty() ? "" : ", ") + e.id;
    }
    error(path, std::string("no ") + kind_name(kind) + " '" + id +
                    "'; available: " + (available.empty() ? std::string("none") : available));
    return nullptr;
  }

  // By component id or by the id of a plugin with one criterion.
  const ComponentEntry* criterion(const std::string& name, const std::string& path) {
    if (name.empty()) return nullptr;
    try {
      return &find_failure_criterion(components_, name, path);
    } catch (const Error& e) {
      diagnostics_.errors.push_back(e.what());
      return nullptr;
    }
  }

  // The importer a file's extension picks when the model names none.
  const ComponentEntry* importer_for(const std::string& file, const std::string& path) {
    std::string extension = std::filesystem::path(file).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const ComponentEntry& e : components_)
      if (e.kind == Kind::Importer &&
          std::find(e.extensions.begin(), e.extensions.end(), extension) != e.extensions.end())
        return &e;
    error(path, "no importer reads '" +
                    (extension.empty() ? std::string("(no extension)") : extension) +
                    "' files; name one with \"importer\"");
    return nullptr;
  }

  // owner["parameters"], each value on its own, so every bad one is
  // reported under its own key.
  void parameters(const ComponentEntry* entry, const ModelJson& owner,
                  const std::string& owner_path) {
    if (!entry || !owner.is_object() || !owner.contains("parameters") ||
        !owner["parameters"].is_object())
      return;
    const ModelJson& values = owner["parameters"];
    for (auto it = values.begin(); it != values.end(); ++it) {
      const std::optional<ParamValue> value = param_from_json(it.value());
      if (!value) continue;  // not a number, boolean or string: the reader reports it
      ParamValues one;
      one.set(it.key(), *value);
      try {
        check_parameters(entry->id, entry->parameters, one);
      } catch (const Error& e) {
        error(key(key(owner_path, "parameters"), it.key()), e.what());
      }
    }
  }

  // The one component of the kind, nullptr when there are none or several.
  const ComponentEntry* only(Kind kind) const {
    const ComponentEntry* found = nullptr;
    for (const ComponentEntry& e : components_) {
      if (e.kind != kind) continue;
      if (found) return nullptr;
      found = &e;
    }
    return found;
  }

 private:
  void error(const std::string& path, const std::string& message) {
    diagnostics_.errors.push_back(path + ": " + message);
  }

  const std::vector<ComponentEntry>& components_;
  ModelDiagnostics& diagnostics_;
};

void check_material(PluginCheck& check, const ModelJson& material, const std::string& path) {
  if (!material.is_object() || !material.contains("criterion")) return;
  const ModelJson& criterion = material["criterion"];
  const std::string criterion_path = key(path, "criterion");
  check.parameters(check.criterion(text_at(criterion, "plugin"), key(criterion_path, "plugin")),
                   criterion, criterion_path);
}

}  // namespace

void check_model_plugins(const ModelJson& document, const std::vector<ComponentEntry>& components,
                         ModelDiagnostics& diagnostics) {
  if (!document.is_object()) return;
  PluginCheck check(components, diagnostics);
  if (document.contains("material")) check_material(check, document["material"], "material");
  const ModelJson& materials = list_at(document, "materials");
  for (std::size_t i = 0; i < materials.size(); ++i)
    check_material(check, materials[i], item("materials", i));

  const ModelJson& excavations = list_at(document, "excavations");
  for (std::size_t i = 0; i < excavations.size(); ++i) {
    const std::string path = item("excavations", i);
    check.component(Kind::Importer, text_at(excavations[i], "importer"), key(path, "importer"));
    const ModelJson& recipe = list_at(excavations[i], "recipe");
    for (std::size_t j = 0; j < recipe.size(); ++j) {
      const std::string part_path = item(key(path, "recipe"), j);
      check.parameters(
          check.component(Kind::Mesher, text_at(recipe[j], "plugin"), key(part_path, "plugin")),
          recipe[j], part_path);
    }
  }

  const ModelJson& datasets = list_at(document, "datasets");
  for (std::size_t i = 0; i < datasets.size(); ++i) {
    const std::string path = item("datasets", i);
    const std::string importer = text_at(datasets[i], "importer"),
                      file = text_at(datasets[i], "file");
    const ComponentEntry* entry = nullptr;
    if (!importer.empty())
      entry = check.component(Kind::Importer, importer, key(path, "importer"));
    else if (!file.empty() && !host_reads(file))
      entry = check.importer_for(file, key(path, "file"));
    check.parameters(entry, datasets[i], path);
  }

  const ModelJson& plans = list_at(document, "level_plans");
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const std::string path = item("level_plans", i);
    const std::string importer = text_at(plans[i], "importer"), file = text_at(plans[i], "drawing");
    if (!importer.empty())
      check.component(Kind::Importer, importer, key(path, "importer"));
    else if (!file.empty())
      check.importer_for(file, key(path, "drawing"));
  }

  const ModelJson& visuals = list_at(document, "visuals");
  for (std::size_t i = 0; i < visuals.size(); ++i) {
    const std::string path = item("visuals", i);
    check.parameters(
        check.component(Kind::Visualizer, text_at(visuals[i], "plugin"), key(path, "plugin")),
        visuals[i], path);
  }

  if (document.contains("analysis")) {
    const ModelJson& analysis = document["analysis"];
    const std::string solver = text_at(analysis, "solver");
    const ComponentEntry* entry = solver.empty()
                                      ? check.only(Kind::Solver)
                                      : check.component(Kind::Solver, solver, "analysis.solver");
    check.parameters(entry, analysis, "analysis");
  }
}

}  // namespace adit::core
