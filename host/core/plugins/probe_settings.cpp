// Where the plugin probe program is (see plugin_registry.h).
#include "core/plugins/plugin_registry.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace adit::core {

ProbeSettings ProbeSettings::standard() {
  ProbeSettings settings;
  settings.cache_file = ProbeCache::standard_file();
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const fs::path beside = exe.parent_path() / "adit-plugin-probe";
  if (const char* chosen = std::getenv("ADIT_PLUGIN_PROBE"); chosen && *chosen) {
    settings.program = chosen;
  } else if (!error && fs::exists(beside, error)) {
    settings.program = beside.string();
  } else {
    // Test programs live outside bin/: they use the build tree's probe.
    settings.program = ADIT_BUILD_PLUGIN_PROBE;
  }
  return settings;
}

}  // namespace adit::core
