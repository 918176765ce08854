// `adit plugins [--json]`: every plugin library found, loaded or refused with
// the reason, and every component with its kind, id, name and parameters.
#include "arguments.h"
#include "command.h"

#include "core/io/report_text.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_registry.h"
#include "core/plugins/registry_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace adit::cli {
namespace {

std::string bound_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void print_parameter(const ParamDesc& d) {
  std::cout << "      " << d.name << " (" << core::param_type_name(d.type) << ", default "
            << core::format_value(d.default_value) << (d.unit.empty() ? "" : " " + d.unit);
  if (std::isfinite(d.min) || std::isfinite(d.max))
    std::cout << ", range [" << bound_text(d.min) << ", " << bound_text(d.max) << "]";
  if (!d.choices.empty()) {
    std::cout << ", one of";
    for (const std::string& c : d.choices) std::cout << " " << c;
  }
  std::cout << ")" << (d.help.empty() ? "" : ": " + d.help) << "\n";
}

void print_text(const core::PluginRegistry& registry) {
  std::cout << "plugin folders, in search order:\n";
  for (const std::string& folder : registry.folders()) std::cout << "  " << folder << "\n";
  std::cout << "\nlibraries:\n";
  if (registry.libraries().empty()) std::cout << "  (none found)\n";
  for (const core::LibraryEntry& library : registry.libraries()) {
    if (library.loaded) {
      std::cout << "  loaded   " << library.path << "\n           " << library.id << " " << library.version
                << " (" << library.name << "; " << library.kinds << "; SDK " << library.sdk_version << ")\n";
    } else {
      std::cout << "  refused  " << library.path << "\n           " << library.reason << "\n";
    }
  }
  std::cout << "\ncomponents:\n";
  if (registry.components().empty()) std::cout << "  (none)\n";
  for (const core::ComponentEntry& c : registry.components()) {
    std::cout << "  " << kind_name(c.kind) << " " << c.id << ": " << c.name << " [" << c.plugin_id << "]\n";
    if (!c.description.empty()) std::cout << "      " << c.description << "\n";
    if (!c.extensions.empty()) {
      std::cout << "      reads";
      for (const std::string& e : c.extensions) std::cout << " " << e;
      std::cout << "\n";
    }
    for (const ParamDesc& d : c.parameters) print_parameter(d);
  }
}

int run_plugins(const std::vector<std::string>& args) {
  Arguments arguments(args, {"--json"}, {});
  if (!arguments.positional().empty()) throw UsageError("unexpected argument '" + arguments.positional()[0] + "'");
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  if (arguments.flag("--json")) {
    nlohmann::json out = core::registry_to_json(registry);
    out["folders"] = registry.folders();
    std::cout << core::report_text(out) << "\n";
  } else {
    print_text(registry);
  }
  return kExitOk;
}

CommandRegistration registration({"plugins", "list plugin libraries (loaded or refused) and their components",
                                  "usage: adit plugins [--json]\n\n"
                                  "Scans the plugin folders, in this order: the build's (next to bin/),\n"
                                  "the installed one, ~/.local/share/adit/plugins (or $XDG_DATA_HOME/adit/plugins)\n"
                                  "and each folder of ADIT_PLUGIN_PATH (colon-separated). Lists every\n"
                                  "library as loaded or refused with the reason, then every component\n"
                                  "with its kind, id, name and parameters.\n\n"
                                  "  --json   machine-readable output (see docs/plugins.md)\n",
                                  run_plugins});

}  // namespace
}  // namespace adit::cli
