// `adit conformance PLUGIN_FILE [--json] [--sample FILE]...`: loads one
// plugin library, runs the contract tests of every interface it implements,
// and ends with "N passed, M failed".
#include "arguments.h"
#include "command.h"

#include "core/io/report_text.h"
#include "core/conformance/conformance_runner.h"
#include "core/plugins/registry_json.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

namespace adit::cli {
namespace {

void print_text(const core::conformance::ConformanceRun& run) {
  const core::LibraryEntry& library = run.library;
  std::cout << library.path << ": ";
  if (library.loaded)
    std::cout << library.id << " " << library.version << " (" << library.kinds << "; SDK " << library.sdk_version << ")\n";
  else
    std::cout << "refused: " << library.reason << "\n";
  for (const core::conformance::CheckResult& r : run.report.results()) {
    std::cout << (r.passed ? "  pass  " : "  FAIL  ");
    if (!r.component_id.empty()) std::cout << "[" << r.component_id << "] ";
    std::cout << r.check;
    if (!r.passed && !r.detail.empty()) std::cout << "\n          " << r.detail;
    std::cout << "\n";
  }
  for (const std::string& note : run.report.notes()) std::cout << "  note  " << note << "\n";
  std::cout << run.report.passed() << " passed, " << run.report.failed() << " failed\n";
}

nlohmann::json to_json(const core::conformance::ConformanceRun& run) {
  nlohmann::json checks = nlohmann::json::array();
  for (const core::conformance::CheckResult& r : run.report.results())
    checks.push_back({{"component", r.component_id}, {"check", r.check}, {"passed", r.passed}, {"detail", r.detail}});
  return {{"library", core::library_to_json(run.library)},
          {"checks", checks},
          {"notes", run.report.notes()},
          {"passed", run.report.passed()},
          {"failed", run.report.failed()}};
}

int run_conformance_command(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--json"}, {}, {"--sample"});
  const std::string& file = arguments.required_positional(0, "PLUGIN_FILE");
  if (arguments.positional().size() > 1) throw UsageError("unexpected argument '" + arguments.positional()[1] + "'");
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    std::cerr << "adit conformance: cannot read " << file << "\n";
    return kExitUsage;
  }
  core::conformance::BatteryContext context;
  for (const std::string& sample : arguments.repeated("--sample")) {
    if (!std::filesystem::is_regular_file(sample, error)) {
      std::cerr << "adit conformance: cannot read sample " << sample << "\n";
      return kExitUsage;
    }
    context.sample_files.push_back(std::filesystem::absolute(sample).string());
  }
  core::conformance::ConformanceRun run = core::conformance::run_conformance(file, context);
  if (arguments.flag("--json"))
    std::cout << core::report_text(to_json(run)) << "\n";
  else
    print_text(run);
  return run.report.failed() == 0 ? kExitOk : kExitInvalidInput;
}

CommandRegistration registration(
    {"conformance", "run the contract tests of the interfaces a plugin implements",
     "usage: adit conformance PLUGIN_FILE [--json] [--sample FILE]...\n\n"
     "Loads that one plugin library (after the same handshake as `adit plugins`),\n"
     "finds which interfaces it implements and runs the generic checks and each\n"
     "interface's battery on every component. Batteries make risky calls in child\n"
     "processes, so a crash or a hang is a failed check. Prints every check and ends with\n"
     "\"N passed, M failed\". Exit code 0 when nothing failed, 1 otherwise, 2 when\n"
     "the file cannot be read.\n\n"
     "  --json          machine-readable output\n"
     "  --sample FILE   a valid input file for importers of its extension (repeatable);\n"
     "                  OBJ, STL, OFF and DXF samples are built in\n",
     run_conformance_command});

}  // namespace
}  // namespace adit::cli
