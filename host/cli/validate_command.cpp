// `adit validate MODEL`: reads a model file and reports every problem with
// its key path. Exit 0 valid, 1 invalid, 2 unreadable (missing, not JSON,
// not an Adit model, newer version) or bad usage.
#include "arguments.h"
#include "command.h"

#include "core/io/report_text.h"
#include "core/model/json_override.h"
#include "core/model/model_file.h"
#include "core/model/model_plugin_check.h"
#include "core/plugins/plugin_registry.h"

#include <filesystem>
#include <iostream>

namespace adit::cli {
namespace {

void print_json(const std::string& path, bool readable, const core::ModelDiagnostics& d) {
  nlohmann::ordered_json out;
  out["model"] = path;
  out["readable"] = readable;
  out["valid"] = readable && d.errors.empty();
  out["errors"] = d.errors;
  out["warnings"] = d.warnings;
  std::cout << core::report_text(out) << "\n";
}

int run_validate(const std::vector<std::string>& args) {
  Arguments a(args, {"--json"}, {}, {"--set"});
  const std::string& path = a.required_positional(0, "MODEL");
  if (a.positional().size() > 1) throw UsageError("validate takes one MODEL");
  const bool json = a.flag("--json");

  core::ModelDiagnostics diagnostics;
  core::ModelJson document;
  try {
    document = core::read_model_json(path);
    core::migrate_model_json(document, diagnostics);
  } catch (const core::UnreadableModel& e) {
    diagnostics.errors.push_back(e.what());
    if (json)
      print_json(path, false, diagnostics);
    else
      std::cerr << "adit validate: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    core::apply_overrides(document, a.repeated("--set"));
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  const std::string folder =
      std::filesystem::absolute(path).lexically_normal().parent_path().string();
  core::model_from_json(document, folder, true, diagnostics);
  // Plugin ids and parameters against the plugins this adit would run with.
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  core::check_model_plugins(document, registry.components(), diagnostics);

  if (json) {
    print_json(path, true, diagnostics);
  } else {
    for (const std::string& w : diagnostics.warnings) std::cerr << path << ": warning: " << w << "\n";
    for (const std::string& e : diagnostics.errors) std::cout << path << ": " << e << "\n";
    if (diagnostics.errors.empty())
      std::cout << path << ": valid\n";
    else
      std::cout << diagnostics.errors.size() << (diagnostics.errors.size() == 1 ? " error\n" : " errors\n");
  }
  return diagnostics.errors.empty() ? kExitOk : kExitInvalidInput;
}

CommandRegistration reg({"validate", "check a model file and report every error by key",
                         "usage: adit validate MODEL [--json] [--set key=value]...\n"
                         "\n"
                         "Reads MODEL (.adit), migrates older versions, applies the --set\n"
                         "overrides (e.g. --set material.E=50000, --set excavations[0].surface=a.obj)\n"
                         "and lists every error with its key path, e.g.\n"
                         "  excavations[1].surface: file not found: stope.obj\n"
                         "Plugin ids and parameters (criterion, solver, meshers, importers,\n"
                         "visuals) are checked against the plugins found, e.g.\n"
                         "  material.criterion.parameters.friction_angle: ... outside its range\n"
                         "Warnings (unknown keys, migration) go to standard error.\n"
                         "  --json   print {\"model\", \"readable\", \"valid\", \"errors\", \"warnings\"}\n"
                         "Exit status: 0 valid, 1 invalid, 2 unreadable (missing, not JSON, not an\n"
                         "Adit model, newer version) or bad usage.\n"
                         "The schema is in docs/model-format.md.\n",
                         run_validate});

}  // namespace
}  // namespace adit::cli
