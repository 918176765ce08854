#include "gui/script_pick.h"

#include "gui/app.h"
#include "gui/script_number.h"

#include <adit/error.h>
#include <adit/viz/axes.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace adit::gui {
namespace {

std::string millimetres(Vec3 p) {
  char text[128];
  std::snprintf(text, sizeof text, "x %.3f y %.3f z %.3f", p.x, p.y, p.z);
  return text;
}

}  // namespace

void run_pick_line(App& app, const std::vector<std::string>& t) {
  if (t.size() != 4) throw Error("usage: pick X Y Z");
  const Vec3 p{script_number(t[1]), script_number(t[2]), script_number(t[3])};
  const Vec3 up = adit::from_enu(app.document.settings().axes, {0, 0, 1});
  const double height = 1e4;
  app.viewport.pick_along(app.document, {p + height * up, -1.0 * up});
  std::ostringstream text;
  if (const auto& sensor = app.viewport.picked_sensor()) {
    text << "picked sensor " << sensor->name << " of " << sensor->dataset << " at "
         << millimetres(sensor->position);
    for (const auto& [key, value] : sensor->attributes) text << "; " << key << " " << value;
  } else if (const auto& event = app.viewport.picked_event()) {
    text << "picked event " << event->event + 1 << " of " << event->dataset << ":";
    for (const auto& [key, value] : event->attributes) text << " " << key << " " << value << ";";
  } else if (const auto& hit = app.viewport.picked()) {
    text << "picked the point " << millimetres(hit->position);
  } else {
    throw Error("pick: nothing shown under " + t[1] + " " + t[2] + " " + t[3]);
  }
  app.log.info(text.str());
}

}  // namespace adit::gui
