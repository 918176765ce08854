#include "core/conformance/conformance_runner.h"

#include "core/conformance/generic_checks.h"
#include "core/plugins/plugin_registry.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace adit::core::conformance {

namespace {

// A fresh folder under the system's temporary folder, removed on scope exit.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "adit-conformance-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error("cannot create a temporary folder in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

void link_importer_battery();

ConformanceRun run_conformance(const std::string& plugin_file, BatteryContext context) {
  link_importer_battery();  // keeps the built-in battery linked in (see battery.h)
  ConformanceRun run;
  PluginRegistry registry;  // no folders: only this one library
  run.library = registry.load_file(plugin_file);
  Report& report = run.report;
  if (!report.expect(run.library.loaded, "library: passes the handshake and loads", run.library.reason)) return run;

  TemporaryFolder temporary;
  const std::string base = context.work_dir.empty() ? temporary.path() : context.work_dir;
  const std::vector<ComponentEntry>& components = registry.components();
  check_library(run.library, components, report);

  int index = 0;
  for (const ComponentEntry& entry : components) {
    ComponentFactory make = [&registry, &entry] { return registry.create_unguarded(entry.id, entry.kind); };
    check_component(entry, make, report);
    std::vector<Battery> batteries = batteries_for(entry.kind);
    if (batteries.empty()) report.note(std::string("no conformance battery for ") + kind_name(entry.kind) + " yet");
    for (const Battery& battery : batteries) {
      BatteryContext own = context;
      own.work_dir = (fs::path(base) / ("component-" + std::to_string(++index))).string();
      fs::create_directories(own.work_dir);
      report.set_component(entry.id);
      try {
        battery.run(make, own, report);
      } catch (const std::exception& e) {
        report.fail(battery.name + " battery: ran to the end", std::string("stopped by an exception: ") + e.what());
      } catch (...) {
        report.fail(battery.name + " battery: ran to the end", "stopped by an exception of unknown type");
      }
    }
  }
  return run;
}

}  // namespace adit::core::conformance
