#include "render/event_layer.h"

#include "core/geometry/point_box.h"
#include "core/seismic/event_selection.h"
#include "core/seismic/event_time.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace adit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Field* scalar(const PointSet& points, const std::string& name) {
  const Field* f = points.attributes.find(name);
  if (!f || f->kind != FieldKind::Scalar || f->values.size() != points.positions.size())
    return nullptr;
  return f;
}

double diagonal(const PointSet& points) {
  core::PointBox box;
  for (Vec3 p : points.positions) box.add(p);
  return std::max(box.diagonal(), 1e-3);
}

double finite_max(const std::vector<double>& values) {
  double m = -std::numeric_limits<double>::infinity();
  for (double v : values)
    if (std::isfinite(v)) m = std::max(m, v);
  return m;
}

std::string short_number(double v, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

std::optional<EventSize> parse_event_size(const std::string& text) {
  if (text == "magnitude") return EventSize::Magnitude;
  if (text == "energy") return EventSize::Energy;
  if (text == "none" || text == "uniform") return EventSize::Uniform;
  return std::nullopt;
}

const char* event_size_name(EventSize size) {
  switch (size) {
    case EventSize::Magnitude:
      return "magnitude";
    case EventSize::Energy:
      return "energy";
    case EventSize::Uniform:
      return "none";
  }
  return "none";
}

std::string colour_attribute(const PointSet& events, const EventDisplay& display) {
  if (!display.colour_by.empty()) return display.colour_by;
  for (const char* name : {"magnitude", "energy", "time"})
    if (scalar(events, name)) return name;
  const std::vector<std::string> any = colourable_attributes(events);
  return any.empty() ? "magnitude" : any.front();
}

EventSize size_law(const PointSet& events, const EventDisplay& display) {
  if (display.size_by) return *display.size_by;
  if (scalar(events, "magnitude")) return EventSize::Magnitude;
  if (scalar(events, "energy")) return EventSize::Energy;
  return EventSize::Uniform;
}

std::vector<double> event_radii(const PointSet& events, EventSize size) {
  const double d = diagonal(events);
  const double r_max = d / 40.0, r_min = d / 400.0;
  std::vector<double> radii(events.positions.size(), d / 200.0);
  if (size == EventSize::Uniform) return radii;
  const char* name = size == EventSize::Magnitude ? "magnitude" : "energy";
  const Field* f = scalar(events, name);
  if (!f) throw Error(std::string("the events have no '") + name + "' attribute to size them by");
  const double top = finite_max(f->values);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double v = f->values[i];
    double r = r_min;
    if (size == EventSize::Magnitude && std::isfinite(v))
      r = r_max * std::pow(10.0, 0.5 * (v - top));
    else if (size == EventSize::Energy && std::isfinite(v) && v > 0 && top > 0)
      r = r_max * std::cbrt(v / top);
    radii[i] = std::clamp(r, r_min, r_max);
  }
  return radii;
}

EventColouring event_colouring(const PointSet& events, const std::string& colour_by) {
  const Field* f = scalar(events, colour_by);
  if (!f) {
    std::string known;
    for (const std::string& a : colourable_attributes(events))
      known += (known.empty() ? "" : ", ") + a;
    throw Error("the events have no scalar attribute '" + colour_by + "' to colour by (they have " +
                (known.empty() ? std::string("none") : known) + ")");
  }
  EventColouring c;
  c.values = f->values;
  if (colour_by == "time") {
    double first = std::numeric_limits<double>::infinity();
    for (double t : f->values)
      if (std::isfinite(t)) first = std::min(first, t);
    const std::string day =
        std::isfinite(first) ? core::seismic::format_time(first).substr(0, 10) : "";
    for (double& t : c.values) t = (t - first) / 86400.0;
    c.title = "days since " + day;
    c.unit = "d";
  } else if (colour_by == "energy") {
    for (double& e : c.values) e = e > 0 ? std::log10(e) : kNaN;
    c.title = "log10 energy";
    c.unit = f->unit.empty() ? "J" : f->unit;
  } else {
    c.title = colour_by;
    c.unit = f->unit;
  }
  return c;
}

std::vector<std::string> colourable_attributes(const PointSet& events) {
  std::vector<std::string> names;
  for (const Field& f : events.attributes.fields)
    if (f.kind == FieldKind::Scalar && f.values.size() == events.positions.size())
      names.push_back(f.name);
  return names;
}

EventGlyphs event_glyphs(const PointSet& events, const EventDisplay& display,
                         const std::string& name) {
  EventGlyphs out;
  out.total = events.positions.size();
  out.events = core::seismic::selected_events(events, display.filter);
  const EventColouring colouring = event_colouring(events, colour_attribute(events, display));
  const std::vector<double> radii = event_radii(events, size_law(events, display));

  SceneLayer& layer = out.layer;
  layer.name = name;
  layer.kind = LayerKind::Spheres;
  // The range of the whole catalogue, so colours do not shift with the window.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : colouring.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = 0, hi = 1;
  SphereSet& spheres = layer.spheres;
  spheres.centres.reserve(out.events.size());
  spheres.radii.reserve(out.events.size());
  spheres.scalars.reserve(out.events.size());
  for (std::size_t i : out.events) {
    spheres.centres.push_back(events.positions[i]);
    spheres.radii.push_back(float(radii[i]));
    spheres.scalars.push_back(float(std::isfinite(colouring.values[i]) ? colouring.values[i] : lo));
  }
  layer.style.use_scalars = true;
  layer.style.scalars = {display.colour_map, float(lo), float(hi > lo ? hi : lo + 1.0), 0};
  layer.field = colouring.title;
  layer.unit = colouring.unit;
  layer.value_min = float(lo);
  layer.value_max = float(hi);
  return out;
}

std::vector<std::pair<std::string, std::string>> event_attributes(const PointSet& events,
                                                                  std::size_t i) {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("#", std::to_string(i + 1));
  for (const Field& f : events.attributes.fields) {
    if (f.kind != FieldKind::Scalar || f.values.size() != events.positions.size()) continue;
    const double v = f.values[i];
    std::string text;
    if (std::isnan(v))
      text = "(none)";
    else if (f.name == "time")
      text = core::seismic::format_time(v) + " UTC";
    else
      text = short_number(v, "%.6g") + (f.unit.empty() ? "" : " " + f.unit);
    out.emplace_back(f.name, text);
  }
  const Vec3 p = events.positions[i];
  out.emplace_back("x", short_number(p.x, "%.3f") + " m");
  out.emplace_back("y", short_number(p.y, "%.3f") + " m");
  out.emplace_back("z", short_number(p.z, "%.3f") + " m");
  return out;
}

std::optional<EventPick> pick_event(const core::Document& document,
                                    const EventDisplayOptions& options, const Ray& ray) {
  std::optional<EventPick> best;
  const PointSet* best_set = nullptr;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const core::Entity& entity = document.at(id);
    const auto& data = std::get<core::DatasetData>(entity.data);
    for (const PointSet& events : data.point_sets) {
      if (!core::seismic::is_event_catalogue(events)) continue;
      const EventDisplay& display = options.of(entity.name);
      std::vector<std::size_t> shown;
      std::vector<double> radii;
      try {
        shown = core::seismic::selected_events(events, display.filter);
        radii = event_radii(events, size_law(events, display));
      } catch (const Error&) {
        continue;  // not drawn either
      }
      for (std::size_t i : shown) {
        // Ray and sphere in double precision (mine coordinates).
        const Vec3 oc = ray.origin - events.positions[i];
        const double b = dot(oc, ray.direction);
        const double c = dot(oc, oc) - radii[i] * radii[i];
        const double disc = b * b - c;
        if (disc < 0) continue;
        const double root = std::sqrt(disc);
        double t = -b - root;
        if (t < 0) t = -b + root;
        if (t < 0 || (best && t >= best->distance)) continue;
        EventPick pick;
        pick.dataset = entity.name;
        pick.event = i;
        pick.position = events.positions[i];
        pick.distance = t;
        best = std::move(pick);
        best_set = &events;
      }
    }
  }
  if (best) best->attributes = event_attributes(*best_set, best->event);
  return best;
}

}  // namespace adit::render
