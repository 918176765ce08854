// Reading and writing `.adit` model files: JSON with "format": "adit-model"
// and "version" (current 1). Older versions are migrated on load, newer ones
// refused. Every problem is reported with its key path, e.g.
//   excavations[1].surface: file not found: stope.obj
//   material.nu: must be in [0, 0.5)
#pragma once

#include "core/model/model.h"
#include "core/plugins/plugin_entries.h"

#include <adit/error.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace adit::core {

// Model JSON keeps the keys in file order (warnings and saved files follow
// the order people wrote).
using ModelJson = nlohmann::ordered_json;

constexpr int kModelFormatVersion = 1;
// A model file is read whole into memory, so a larger one (a stray 200 MB
// file given by mistake) is refused before reading; triangle geometry lives in
// the surface files a model names, which are read by their importers.
constexpr std::uintmax_t kLargestModelFileBytes = 64u * 1024 * 1024;
constexpr const char* kModelFormatName = "adit-model";

// The file cannot be read as a model at all: missing, not JSON, not an Adit
// model, or a newer version (`adit validate` exits 2 for these).
class UnreadableModel : public Error {
 public:
  using Error::Error;
};

// The file was read but holds errors; all of them, one line each, each
// starting with the key path (`adit validate` exits 1).
class InvalidModel : public Error {
 public:
  explicit InvalidModel(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

struct ModelDiagnostics {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;  // unknown keys, migration notes
};

struct LoadOptions {
  std::vector<std::string> overrides;  // "key=value", applied after migration
  bool require_files = true;           // report referenced files that are missing
  // When given (PluginRegistry::components()), every plugin the model names
  // and every parameter value is checked against them (model_plugin_check.h).
  const std::vector<ComponentEntry>* plugins = nullptr;
};

// Load, migrate, override, parse, validate. Throws UnreadableModel or
// InvalidModel; warnings (unknown keys, ...) go to *warnings when given.
Model load_model(const std::string& path, const LoadOptions& options = {},
                 std::vector<std::string>* warnings = nullptr);

// load_model without refusing on errors: every error goes to
// diagnostics.errors and the model holds defaults where a value was invalid
// (the desktop program opens it with the errors listed). Throws only
// UnreadableModel.
Model load_model_listing_errors(const std::string& path, const LoadOptions& options,
                                ModelDiagnostics& diagnostics);

// Steps of load_model, for callers that need them separately (validate, GUI):
// read + parse JSON (throws UnreadableModel)...
ModelJson read_model_json(const std::string& path);
// ...bring an older layout up to version 1 (throws UnreadableModel for a
// newer version or a missing/wrong "format"); notes go to warnings...
void migrate_model_json(ModelJson& document, ModelDiagnostics& diagnostics);
// ...and turn version-1 JSON into a Model, collecting every error. Relative
// paths are resolved against base_dir; files are checked when require_files.
Model model_from_json(const ModelJson& document, const std::string& base_dir,
                      bool require_files, ModelDiagnostics& diagnostics);

// Version-1 JSON with paths relative to base_dir (the model file's folder).
ModelJson model_to_json(const Model& model, const std::string& base_dir);
// model_to_json, pretty-printed, written with atomic_write.
void save_model(const Model& model, const std::string& path);

}  // namespace adit::core
