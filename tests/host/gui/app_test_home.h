// Set-up shared by the App tests that load the built plugins: a fresh
// settings home under the build tree (recent files and recovery stay out of
// the user's home) and options without the recovery prompt.
#pragma once

#include "gui/app.h"

#include <cstdlib>
#include <filesystem>

namespace adit::gui::test {

// Empties <build>/tests/NAME, makes it the program's home and points the
// plugin search at the build's plugins.
inline std::filesystem::path fresh_app_home(const char* name) {
  const std::filesystem::path home = std::filesystem::path(ADIT_BINARY_DIR) / "tests" / name;
  std::filesystem::remove_all(home);
  std::filesystem::create_directories(home);
  setenv("ADIT_GUI_HOME", home.c_str(), 1);
  setenv("ADIT_PLUGIN_PATH", ADIT_BUILD_PLUGIN_DIR, 1);
  return home;
}

// Layers are built when the scene is (not in the background), so a test
// reads them at once.
inline AppOptions quiet_options() {
  AppOptions options;
  options.offer_recovery = false;
  options.layers_in_background = false;
  return options;
}

}  // namespace adit::gui::test
