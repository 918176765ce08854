// The script's `pick X Y Z` line: a click on the point of the view straight
// above X Y Z, through the function the viewport's clicks call
// (Viewport::pick_along), with a ray straight down from high above it. The
// nearest of a surface point, an event and a sensor marker is picked; its
// window opens as after a click, and the log names what was picked (a
// sensor's name and position, an event's columns, a point's coordinates).
#pragma once

#include <string>
#include <vector>

namespace adit::gui {

class App;

// t: the line's tokens, t[0] == "pick". Throws adit::Error with the usage,
// or when nothing is under the point.
void run_pick_line(App& app, const std::vector<std::string>& t);

}  // namespace adit::gui
