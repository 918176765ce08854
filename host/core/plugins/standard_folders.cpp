// Where plugins are looked for, in order (see plugin_registry.h).
#include "core/plugins/plugin_registry.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace adit::core {

namespace {

fs::path executable_dir() {
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path(error) : exe.parent_path();
}

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

std::vector<std::string> PluginRegistry::standard_folders() {
  std::vector<std::string> folders;
  const fs::path exe_dir = executable_dir();
  folders.push_back((exe_dir / ".." / "plugins").lexically_normal().string());
  folders.push_back((exe_dir / ".." / ADIT_INSTALL_PLUGIN_DIR_REL).lexically_normal().string());

  fs::path data_home = env("XDG_DATA_HOME");
  if (data_home.empty() || data_home.is_relative()) {  // the XDG spec ignores relative values
    const std::string home = env("HOME");
    data_home = home.empty() ? fs::path() : fs::path(home) / ".local" / "share";
  }
  if (!data_home.empty()) folders.push_back((data_home / "adit" / "plugins").string());

  const std::string path_list = env("ADIT_PLUGIN_PATH");
  std::size_t start = 0;
  while (start <= path_list.size()) {
    std::size_t end = path_list.find(':', start);
    if (end == std::string::npos) end = path_list.size();
    if (end > start) folders.push_back(path_list.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

}  // namespace adit::core
