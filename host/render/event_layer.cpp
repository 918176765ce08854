#include "render/event_layer.h"

#include "core/geometry/point_box.h"
#include "core/seismic/event_selection.h"
#include "core/seismic/event_time.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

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

RenderMesh event_sphere(int subdivisions) {
  if (subdivisions < 0) {  // an octahedron: 8 triangles
    RenderMesh mesh;
    mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    mesh.normals = mesh.positions;
    mesh.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    return mesh;
  }
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::uint32_t> f = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                  1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                  3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                  4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
  for (Vec3& p : v) p = (1.0 / norm(p)) * p;
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      const Vec3 m = 0.5 * (v[a] + v[b]);
      v.push_back((1.0 / norm(m)) * m);
      return middle[key] = std::uint32_t(v.size() - 1);
    };
    std::vector<std::uint32_t> finer;
    for (std::size_t i = 0; i < f.size(); i += 3) {
      const std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(finer);
  }
  RenderMesh mesh;
  mesh.positions = v;
  mesh.normals = v;  // a unit sphere's normal is its position
  mesh.indices = std::move(f);
  return mesh;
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
  layer.kind = LayerKind::Glyphs;
  // Fewer facets for big catalogues: 320 triangles look round; on a
  // software renderer the frame time follows the triangle count, so a
  // catalogue past 50,000 events gets octahedra (a few pixels each there).
  layer.glyphs.shape = event_sphere(out.total <= 5000    ? 2
                                    : out.total <= 20000 ? 1
                                    : out.total <= 50000 ? 0
                                                         : -1);
  // The range of the whole catalogue, so colours do not shift with the window.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : colouring.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = 0, hi = 1;
  layer.glyphs.instances.reserve(out.events.size());
  for (std::size_t i : out.events) {
    const double r = radii[i];
    const double value = std::isfinite(colouring.values[i]) ? colouring.values[i] : lo;
    layer.glyphs.instances.push_back(
        {events.positions[i], {Vec3{r, 0, 0}, Vec3{0, r, 0}, Vec3{0, 0, r}}, float(value)});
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
