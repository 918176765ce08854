// Older model layouts brought up to the current version, one step per
// version. Version 0 (the pre-release layout, see docs/model-format.md):
//   "rock": {"youngs_modulus", "poisson_ratio"}       -> "material": {"E", "nu"}
//   "stress": {"xx", "yy", "zz", "xy", "yz", "zx"}    -> "field_stress": {"sxx", ...}
//   "openings": [{"name", "mesh"}]                    -> "excavations": [{"name", "surface"}]
//   "grid": {"origin", "size", "cells"}               -> "grids": [{"name": "grid", ...}]
#include "core/model/model_file.h"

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
}

}  // namespace adit::core
