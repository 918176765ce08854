#include "core/model/model_file.h"

#include "core/model/atomic_write.h"
#include "core/model/json_format.h"
#include "core/model/json_override.h"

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
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw UnreadableModel(path + ": file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UnreadableModel(path + ": cannot open");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return ModelJson::parse(buffer.str());
  } catch (const nlohmann::json::parse_error& e) {
    // e.what() names the line and column ("... at line 3, column 5: ...").
    throw UnreadableModel(path + ": not valid JSON: " + e.what());
  }
}

Model load_model(const std::string& path, const LoadOptions& options,
                 std::vector<std::string>* warnings) {
  ModelJson document = read_model_json(path);
  ModelDiagnostics diagnostics;
  try {
    migrate_model_json(document, diagnostics);
  } catch (const UnreadableModel& e) {
    throw UnreadableModel(path + ": " + e.what());
  }
  try {
    apply_overrides(document, options.overrides);
  } catch (const Error& e) {
    throw InvalidModel({e.what()});
  }
  Model model = model_from_json(document, folder_of(path), options.require_files, diagnostics);
  if (warnings)
    warnings->insert(warnings->end(), diagnostics.warnings.begin(), diagnostics.warnings.end());
  if (!diagnostics.errors.empty()) throw InvalidModel(diagnostics.errors);
  return model;
}

void save_model(const Model& model, const std::string& path) {
  atomic_write(path, format_json(model_to_json(model, folder_of(path))));
}

}  // namespace adit::core
