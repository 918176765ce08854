#include "gui/script_events.h"

#include "core/seismic/event_selection.h"
#include "core/seismic/event_time.h"
#include "gui/app.h"
#include "gui/script_number.h"

#include <adit/error.h>
#include <adit/viz/axes.h>

#include <cmath>
#include <sstream>

namespace adit::gui {
namespace {

const char* const kUsage =
    "events [DATASET] time FROM TO|off | magnitude MIN MAX|off | colour ATTR | "
    "size magnitude|energy|none | density count|distribute [energy] [grid NAME|cells N]|off | "
    "play [DAYS_PER_SECOND] [once] | pause | advance SECONDS | pick X Y Z";

double time_of(const std::string& text) {
  const std::optional<double> t = core::seismic::parse_time(text);
  if (!t) throw Error("'" + text + "' is not a time (2026-03-02T06:15, or seconds since 1970)");
  return *t;
}

void need(const std::vector<std::string>& t, std::size_t count) {
  if (t.size() < count) throw Error(std::string("usage: ") + kUsage);
}

void log_counts(App& app, const std::string& name, const PointSet& events) {
  const render::EventDisplay& d = SeismicState::display(app, name);
  const std::size_t shown = core::seismic::selected_events(events, d.filter).size();
  app.log.info(name + ": " + std::to_string(shown) + " of " +
               std::to_string(events.positions.size()) + " events shown");
}

}  // namespace

void run_events_line(App& app, const std::vector<std::string>& line) {
  const auto catalogues = SeismicState::catalogues(app);
  if (catalogues.empty()) throw Error("the document has no event catalogue");
  // The catalogue named first, or the only one.
  std::vector<std::string> t(line.begin() + 1, line.end());
  std::string name;
  const PointSet* events = nullptr;
  for (const auto& [n, points] : catalogues)
    if (!t.empty() && t[0] == n) name = n, events = points;
  if (events) {
    t.erase(t.begin());
  } else if (catalogues.size() == 1) {
    name = catalogues[0].first;
    events = catalogues[0].second;
  } else {
    throw Error("events: name the catalogue first (the document has " +
                std::to_string(catalogues.size()) + ")");
  }
  need(t, 1);
  render::EventDisplay& d = SeismicState::display(app, name);
  CatalogueControls& c = app.seismic.controls(name);
  const std::string& what = t[0];
  if (what == "time") {
    need(t, 2);
    if (t[1] == "off") {
      d.filter.from.reset();
      d.filter.to.reset();
    } else {
      need(t, 3);
      const double from = time_of(t[1]), to = time_of(t[2]);
      if (to < from) throw Error("events time: TO is before FROM");
      d.filter.from = from;
      d.filter.to = to;
    }
  } else if (what == "magnitude") {
    need(t, 2);
    if (t[1] == "off") {
      d.filter.min_magnitude.reset();
      d.filter.max_magnitude.reset();
    } else {
      need(t, 3);
      const double lo = script_number(t[1]), hi = script_number(t[2]);
      if (hi < lo) throw Error("events magnitude: MAX is below MIN");
      d.filter.min_magnitude = lo;
      d.filter.max_magnitude = hi;
    }
  } else if (what == "colour") {
    need(t, 2);
    render::event_colouring(*events, t[1]);  // throws naming the attributes there are
    d.colour_by = t[1];
  } else if (what == "size") {
    need(t, 2);
    const auto law = render::parse_event_size(t[1]);
    if (!law) throw Error("events size: magnitude, energy or none, not '" + t[1] + "'");
    render::event_radii(*events, *law);  // throws when the attribute is missing
    d.size_by = law;
  } else if (what == "density") {
    need(t, 2);
    if (t[1] == "off") {
      c.density.enabled = false;
    } else {
      if (t[1] != "count" && t[1] != "distribute")
        throw Error("events density: count or distribute, not '" + t[1] + "'");
      DensityLayerSettings s;
      s.enabled = true;
      s.method = t[1] == "count" ? core::seismic::DensityMethod::Count
                                 : core::seismic::DensityMethod::Distribute;
      for (std::size_t i = 2; i < t.size(); ++i) {
        if (t[i] == "energy") {
          s.quantity = core::seismic::DensityQuantity::Energy;
        } else if (t[i] == "grid" && i + 1 < t.size()) {
          s.grid = t[++i];
        } else if (t[i] == "cells" && i + 1 < t.size()) {
          const double n = script_number(t[++i]);
          if (n < 1 || n > 512 || n != std::floor(n))
            throw Error("events density: cells from 1 to 512");
          s.cells = int(n);
        } else {
          throw Error(std::string("usage: ") + kUsage);
        }
      }
      SeismicState::density_box(app, *events, s);  // a bad grid fails the line
      c.density = s;
    }
  } else if (what == "play") {
    if (t.size() > 1 && t[1] != "once") {
      const double speed = script_number(t[1]);
      if (!(speed > 0)) throw Error("events play: the speed must be above 0 days a second");
      c.playback.days_per_second = speed;
    }
    c.playback.loop = t.back() != "once";
    c.playback.playing = true;
  } else if (what == "pause") {
    c.playback.playing = false;
  } else if (what == "advance") {
    need(t, 2);
    const double seconds = script_number(t[1]);
    if (!(seconds >= 0)) throw Error("events advance: seconds from 0");
    app.seismic.tick(app, seconds);
  } else if (what == "pick") {
    need(t, 4);
    const Vec3 p{script_number(t[1]), script_number(t[2]), script_number(t[3])};
    const Vec3 up = adit::from_enu(app.document.settings().axes, {0, 0, 1});
    const double height = 1e4;
    const auto pick = render::pick_event(app.document, app.viewport.options().events,
                                         {p + height * up, -1.0 * up});
    if (!pick) throw Error("events pick: no event shown under that point");
    std::ostringstream text;
    text << "picked event " << pick->event + 1 << " of " << pick->dataset << ":";
    for (const auto& [key, value] : pick->attributes) text << " " << key << " " << value << ";";
    app.log.info(text.str());
    return;
  } else {
    throw Error(std::string("usage: ") + kUsage);
  }
  app.seismic.changed(app, name);
  app.seismic.finish(app);
  log_counts(app, name, *events);
}

}  // namespace adit::gui
