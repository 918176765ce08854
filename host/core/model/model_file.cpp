#include "core/model/model_file.h"

#include "core/model/atomic_write.h"
#include "core/model/json_format.h"
#include "core/model/json_key_tracker.h"
#include "core/model/json_override.h"
#include "core/model/model_plugin_check.h"

#include <adit/file_checks.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace adit::core {
namespace {

namespace fs = std::filesystem;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

std::string folder_of(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().parent_path().string();
}

}  // namespace

InvalidModel::InvalidModel(std::vector<std::string> errors)
    : Error(join_lines(errors)), errors_(std::move(errors)) {}

ModelJson read_model_json(const std::string& path) {
  if (const std::optional<std::string> problem = not_a_data_file(path))
    throw UnreadableModel(path + ": " + *problem);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kLargestModelFileBytes)
    throw UnreadableModel(path + ": " + std::to_string(size / (1024 * 1024)) +
                          " MiB is more than a model file may hold (64 MiB); keep large "
                          "geometry in surface files that the model names");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableModel(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  JsonKeyTracker where;
  try {
    return ModelJson::parse(buffer.str(), where.callback());
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() names the line and column ("... at line 3, column 5: ...").
    throw UnreadableModel(path + ": not valid JSON: " + e.what());
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") is reported without a
    // position by the parser; the key being read says where it is.
    throw UnreadableModel(path + ": " + where.path() + ": " + e.what() +
                          " (numbers must be finite)");
  }
}

Model load_model_listing_errors(const std::string& path, const LoadOptions& options,
                                ModelDiagnostics& diagnostics) {
  ModelJson document = read_model_json(path);
  try {
    migrate_model_json(document, diagnostics);
  } catch (const UnreadableModel& e) {
    throw UnreadableModel(path + ": " + e.what());
  }
  try {
    apply_overrides(document, options.overrides);
  } catch (const Error& e) {
    diagnostics.errors.push_back(e.what());
  }
  Model model = model_from_json(document, folder_of(path), options.require_files, diagnostics);
  if (options.plugins) check_model_plugins(document, *options.plugins, diagnostics);
  return model;
}

Model load_model(const std::string& path, const LoadOptions& options,
                 std::vector<std::string>* warnings) {
  ModelDiagnostics diagnostics;
  Model model = load_model_listing_errors(path, options, diagnostics);
  if (warnings)
    warnings->insert(warnings->end(), diagnostics.warnings.begin(), diagnostics.warnings.end());
  if (!diagnostics.errors.empty()) throw InvalidModel(diagnostics.errors);
  return model;
}

void save_model(const Model& model, const std::string& path) {
  atomic_write(path, format_json(model_to_json(model, folder_of(path))));
}

}  // namespace adit::core
