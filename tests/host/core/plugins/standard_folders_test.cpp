// The search order of the standard plugin folders and its environment.
#include "core/plugins/plugin_registry.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using adit::core::PluginRegistry;

namespace {

// Sets an environment variable for one scope, restoring the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    had_ = std::getenv(name) != nullptr;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_, old_.c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("standard folders: build, installed, per-user, then ADIT_PLUGIN_PATH in order") {
  ScopedEnv data("XDG_DATA_HOME", "/data/home");
  ScopedEnv path("ADIT_PLUGIN_PATH", "/first:/second::/third");
  const auto folders = PluginRegistry::standard_folders();
  const std::filesystem::path exe_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  REQUIRE(folders.size() == 6);
  CHECK(folders[0] == (exe_dir.parent_path() / "plugins").string());
  CHECK(folders[1] == (exe_dir.parent_path() / ADIT_INSTALL_PLUGIN_DIR_REL).lexically_normal().string());
  CHECK(folders[2] == "/data/home/adit/plugins");
  CHECK(folders[3] == "/first");
  CHECK(folders[4] == "/second");  // the empty entry between :: is skipped
  CHECK(folders[5] == "/third");
}

TEST_CASE("standard folders: without XDG_DATA_HOME the per-user folder is under HOME") {
  ScopedEnv data("XDG_DATA_HOME", nullptr);
  ScopedEnv home("HOME", "/home/someone");
  ScopedEnv path("ADIT_PLUGIN_PATH", nullptr);
  const auto folders = PluginRegistry::standard_folders();
  REQUIRE(folders.size() == 3);
  CHECK(folders[2] == "/home/someone/.local/share/adit/plugins");
}
