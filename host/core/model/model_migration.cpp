// Older model layouts brought up to the current version, one step per
// version. Version 0 (the pre-release layout, see docs/model-format.md):
//   "rock": {"youngs_modulus", "poisson_ratio"}       -> "material": {"E", "nu"}
//   "stress": {"xx", "yy", "zz", "xy", "yz", "zx"}    -> "field_stress": {"sxx", ...}
//   "openings": [{"name", "mesh"}]                    -> "excavations": [{"name", "surface"}]
//   "grid": {"origin", "size", "cells"}               -> "grids": [{"name": "grid", ...}]
// And, in a model of any version, the plugin and component ids of the
// bundled plugins from before the id scheme of docs/plugins.md
// ("mohr-coulomb" -> "adit.failure_criterion.mohr_coulomb"), with a warning.
#include "core/model/model_file.h"

#include <utility>

namespace adit::core {
namespace {

// Renames key `from` of `object` to `to`, keeping the rest in place.
void rename_key(ModelJson& object, const std::string& from, const std::string& to) {
  if (!object.is_object() || !object.contains(from) || object.contains(to)) return;
  ModelJson renamed = ModelJson::object();
  for (auto it = object.begin(); it != object.end(); ++it)
    renamed[it.key() == from ? to : it.key()] = it.value();
  object = std::move(renamed);
}

void migrate_0_to_1(ModelJson& doc) {
  if (doc.contains("rock")) {
    rename_key(doc["rock"], "youngs_modulus", "E");
    rename_key(doc["rock"], "poisson_ratio", "nu");
    rename_key(doc, "rock", "material");
  }
  if (doc.contains("stress")) {
    for (const char* c : {"xx", "yy", "zz", "xy", "yz", "zx"})
      rename_key(doc["stress"], c, std::string("s") + c);
    rename_key(doc, "stress", "field_stress");
  }
  if (doc.contains("openings")) {
    ModelJson& openings = doc["openings"];
    if (openings.is_array())
      for (ModelJson& opening : openings) rename_key(opening, "mesh", "surface");
    rename_key(doc, "openings", "excavations");
  }
  if (doc.contains("grid") && doc["grid"].is_object() && !doc.contains("grids")) {
    ModelJson grid = ModelJson::object();
    grid["name"] = "grid";
    for (auto it = doc["grid"].begin(); it != doc["grid"].end(); ++it) grid[it.key()] = it.value();
    ModelJson grids = ModelJson::array();
    grids.push_back(std::move(grid));
    doc["grid"] = std::move(grids);
    rename_key(doc, "grid", "grids");
  }
  doc["version"] = 1;
}

// Bundled plugins' ids before the scheme of docs/plugins.md: component ids
// first, then plugin ids (which model files may name for a criterion).
const std::pair<const char*, const char*> kRenamedIds[] = {
    {"surface-importer", "adit.importer.surface"},
    {"dxf-importer", "adit.importer.dxf"},
    {"adit.extrusion", "adit.mesher.extrusion"},
    {"adit.skin", "adit.mesher.skin"},
    {"adit.quadtree-facer", "adit.mesher.quadtree_facer"},
    {"bem-solver", "adit.solver.bem"},
    {"isosurface", "adit.visualizer.isosurface"},
    {"cutting-plane", "adit.visualizer.cutting_plane"},
    {"wall-contours", "adit.visualizer.wall_contours"},
    {"stress-ribbons", "adit.visualizer.stress_ribbons"},
    {"tensor-glyphs", "adit.visualizer.tensor_glyphs"},
    {"mohr-coulomb", "adit.failure_criterion.mohr_coulomb"},
    {"hoek-brown", "adit.failure_criterion.hoek_brown"},
    {"generalized-hoek-brown", "adit.failure_criterion.generalized_hoek_brown"},
    {"adit.surface-io", "adit.surface_io"},
    {"adit.dxf-import", "adit.dxf_import"},
    {"adit.bem", "adit.bem_solver"},
    {"adit.mohr-coulomb", "adit.mohr_coulomb"},
    {"adit.hoek-brown", "adit.hoek_brown"},
    {"adit.generalized-hoek-brown", "adit.generalized_hoek_brown"},
};

// Replaces an old id at object[key] (a string) and says so.
void rename_id(ModelJson& object, const char* key, const std::string& where, ModelDiagnostics& diagnostics) {
  if (!object.is_object()) return;
  auto value = object.find(key);
  if (value == object.end() || !value->is_string()) return;
  const std::string old_id = value->get<std::string>();
  for (const auto& [from, to] : kRenamedIds) {
    if (old_id != from) continue;
    *value = to;
    diagnostics.warnings.push_back(where + "." + key + ": '" + old_id + "' is now called '" + to +
                                   "'; saving writes the new id");
    return;
  }
}

template <class F>
void for_each_item(ModelJson& doc, const char* list, F&& f) {
  auto items = doc.find(list);
  if (items == doc.end() || !items->is_array()) return;
  for (std::size_t i = 0; i < items->size(); ++i) f((*items)[i], std::string(list) + "[" + std::to_string(i) + "]");
}

void migrate_plugin_ids(ModelJson& doc, ModelDiagnostics& diagnostics) {
  const auto criterion_of = [&](ModelJson& material, const std::string& where) {
    if (material.is_object() && material.contains("criterion"))
      rename_id(material["criterion"], "plugin", where + ".criterion", diagnostics);
  };
  if (doc.contains("material")) criterion_of(doc["material"], "material");
  for_each_item(doc, "materials", criterion_of);
  for_each_item(doc, "excavations", [&](ModelJson& excavation, const std::string& where) {
    rename_id(excavation, "importer", where, diagnostics);
    if (!excavation.is_object() || !excavation.contains("recipe") || !excavation["recipe"].is_array()) return;
    ModelJson& recipe = excavation["recipe"];
    for (std::size_t i = 0; i < recipe.size(); ++i)
      rename_id(recipe[i], "plugin", where + ".recipe[" + std::to_string(i) + "]", diagnostics);
  });
  for_each_item(doc, "datasets", [&](ModelJson& dataset, const std::string& where) {
    rename_id(dataset, "importer", where, diagnostics);
  });
  for_each_item(doc, "visuals", [&](ModelJson& visual, const std::string& where) {
    rename_id(visual, "plugin", where, diagnostics);
  });
  if (doc.contains("analysis")) rename_id(doc["analysis"], "solver", "analysis", diagnostics);
  if (doc.contains("plugins") && doc["plugins"].is_object()) {
    ModelJson& plugins = doc["plugins"];
    for (auto it = plugins.begin(); it != plugins.end(); ++it) rename_id(plugins, it.key().c_str(), "plugins", diagnostics);
  }
}

}  // namespace

void migrate_model_json(ModelJson& document, ModelDiagnostics& diagnostics) {
  if (!document.is_object()) throw UnreadableModel("not an Adit model (expected a JSON object)");
  auto format = document.find("format");
  if (format == document.end())
    throw UnreadableModel("not an Adit model: \"format\": \"adit-model\" is missing");
  if (!format->is_string() || format->get<std::string>() != kModelFormatName)
    throw UnreadableModel(std::string("not an Adit model: format must be \"") +
                          kModelFormatName + "\"");
  auto version = document.find("version");
  if (version == document.end() || !version->is_number_integer())
    throw UnreadableModel("version: missing or not a whole number");
  const long long found = version->get<long long>();
  if (found > kModelFormatVersion)
    throw UnreadableModel("version " + std::to_string(found) +
                          " is newer than this Adit reads (up to " +
                          std::to_string(kModelFormatVersion) + "); please update Adit");
  if (found < 0) throw UnreadableModel("version: must be >= 0");
  if (found == 0) {
    migrate_0_to_1(document);
    diagnostics.warnings.push_back("migrated from version 0 to version 1; saving writes version 1");
  }
  migrate_plugin_ids(document, diagnostics);
}

}  // namespace adit::core
