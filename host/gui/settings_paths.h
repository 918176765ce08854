// Where the desktop program keeps its own files: the recent-files list in
// $XDG_CONFIG_HOME/adit (~/.config/adit), the recovery file in
// $XDG_STATE_HOME/adit (~/.local/state/adit). ADIT_GUI_HOME, when set,
// replaces both (tests use it to stay out of the user's home).
#pragma once

#include <string>

namespace adit::gui {

std::string config_folder();  // created on demand
std::string state_folder();

}  // namespace adit::gui
