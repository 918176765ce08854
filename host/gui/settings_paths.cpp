#include "gui/settings_paths.h"

#include <cstdlib>
#include <filesystem>

namespace adit::gui {
namespace {

std::string folder(const char* xdg_variable, const char* home_default) {
  std::filesystem::path base;
  if (const char* override_home = std::getenv("ADIT_GUI_HOME"); override_home && *override_home)
    base = override_home;
  else if (const char* xdg = std::getenv(xdg_variable); xdg && *xdg)
    base = std::filesystem::path(xdg) / "adit";
  else if (const char* home = std::getenv("HOME"); home && *home)
    base = std::filesystem::path(home) / home_default / "adit";
  else
    base = std::filesystem::temp_directory_path() / "adit";
  std::error_code error;
  std::filesystem::create_directories(base, error);
  return base.string();
}

}  // namespace

std::string config_folder() { return folder("XDG_CONFIG_HOME", ".config"); }
std::string state_folder() { return folder("XDG_STATE_HOME", ".local/state"); }

}  // namespace adit::gui
