#include "gui/seismic_state.h"

#include "core/geometry/point_box.h"
#include "core/seismic/event_selection.h"
#include "gui/app.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::gui {
namespace {

constexpr double kDay = 86400.0;

std::optional<std::pair<double, double>> span_of(const PointSet& events, const char* name) {
  const Field* f = events.attributes.find(name);
  if (!f || f->values.size() != events.positions.size()) return std::nullopt;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : f->values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace

CatalogueSpan catalogue_span(const PointSet& events) {
  return {span_of(events, "time"), span_of(events, "magnitude")};
}

std::string density_dataset_name(const std::string& dataset,
                                 core::seismic::DensityQuantity quantity) {
  return dataset + (quantity == core::seismic::DensityQuantity::Energy ? " energy density"
                                                                       : " event density");
}

std::vector<std::pair<std::string, const PointSet*>> SeismicState::catalogues(const App& app) {
  std::vector<std::pair<std::string, const PointSet*>> out;
  for (core::EntityId id : app.document.ids(core::EntityKind::Dataset)) {
    const core::Entity& entity = app.document.at(id);
    for (const PointSet& points : std::get<core::DatasetData>(entity.data).point_sets)
      if (core::seismic::is_event_catalogue(points)) {
        out.emplace_back(entity.name, &points);
        break;
      }
  }
  return out;
}

render::EventDisplay& SeismicState::display(App& app, const std::string& dataset) {
  render::EventDisplayOptions& events = app.viewport.options().events;
  auto it = events.per_dataset.find(dataset);
  if (it == events.per_dataset.end())
    it = events.per_dataset.emplace(dataset, events.defaults).first;
  return it->second;
}

core::GridSpec SeismicState::density_box(const App& app, const PointSet& events,
                                         const DensityLayerSettings& settings) {
  if (!settings.grid.empty()) {
    const core::EntityId id = app.document.find_by_name(core::EntityKind::Grid, settings.grid);
    if (id == core::kNoEntity) throw Error("the model has no grid named '" + settings.grid + "'");
    const core::GridSpec spec = std::get<core::GridData>(app.document.at(id).data).spec;
    for (int a = 0; a < 3; ++a)
      if (!(spec.cells[a] > 0))
        throw Error("grid '" + settings.grid + "' is flat along " + std::string(1, "xyz"[a]) +
                    ": a density needs a volume grid");
    return spec;
  }
  // A box 5% beyond the events, cells of one size with `cells` along the longest side.
  core::PointBox box;
  for (Vec3 p : events.positions) box.add(p);
  const Vec3 extent = box.hi - box.lo;
  const double longest = std::max({extent.x, extent.y, extent.z, 1.0});
  const double margin = 0.05 * longest;
  const double h = (longest + 2 * margin) / std::max(settings.cells, 1);
  core::GridSpec spec;
  spec.name = "around the events";
  const double e[3] = {extent.x, extent.y, extent.z};
  double origin[3] = {box.lo.x, box.lo.y, box.lo.z}, size[3];
  for (int a = 0; a < 3; ++a) {
    spec.cells[a] = std::max(1, int(std::ceil((e[a] + 2 * margin) / h)));
    size[a] = spec.cells[a] * h;
    origin[a] -= 0.5 * (size[a] - e[a]);
  }
  spec.origin = {origin[0], origin[1], origin[2]};
  spec.size = {size[0], size[1], size[2]};
  return spec;
}

void SeismicState::changed(App& app, const std::string& dataset) {
  app.viewport.scene_changed();
  request_density(app, dataset);
}

void SeismicState::request_density(App& app, const std::string& dataset) {
  CatalogueControls& c = controls(dataset);
  const PointSet* events = nullptr;
  for (const auto& [name, points] : catalogues(app))
    if (name == dataset) events = points;
  const bool wanted = c.density.enabled && events;
  const std::string target = density_dataset_name(dataset, c.density.quantity);
  // A dataset of the other quantity, or of a density turned off, goes.
  if (!c.density_dataset.empty() && (!wanted || c.density_dataset != target)) {
    const core::EntityId old =
        app.document.find_by_name(core::EntityKind::Dataset, c.density_dataset);
    if (old != core::kNoEntity) app.document.remove(old);
    c.density_dataset.clear();
  }
  if (!wanted) return;
  DensityRequest request;
  request.events = std::make_shared<const PointSet>(*events);
  try {
    request.box = density_box(app, *events, c.density);
  } catch (const Error& e) {
    c.density_error = e.what();
    return;
  }
  request.options.method = c.density.method;
  request.options.quantity = c.density.quantity;
  request.options.filter = display(app, dataset).filter;
  c.job->request(std::move(request));
}

void SeismicState::take(App& app, const std::string& dataset, CatalogueControls& c,
                        DensityOutcome outcome) {
  c.density_error = outcome.error;
  c.density_milliseconds = outcome.milliseconds;
  if (!outcome.error.empty() || !c.density.enabled) return;
  c.density_inside = outcome.result.inside;
  c.density_total = outcome.result.total;
  core::DatasetData data;  // no source file: derived, not saved with the model
  data.grids.push_back(std::move(outcome.result.grid));
  const std::string name = density_dataset_name(dataset, c.density.quantity);
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, name);
  if (id == core::kNoEntity)
    app.document.add(name, std::move(data));
  else
    app.document.set_data(id, std::move(data));
  c.density_dataset = name;
}

void SeismicState::tick(App& app, double seconds) {
  for (const auto& [name, events] : catalogues(app)) {
    CatalogueControls& c = controls(name);
    if (c.playback.playing) {
      const CatalogueSpan span = catalogue_span(*events);
      render::EventDisplay& d = display(app, name);
      if (!span.time) {
        c.playback.playing = false;
      } else {
        const auto [first, last] = *span.time;
        double from = d.filter.from.value_or(first), to = d.filter.to.value_or(last);
        if (to - from >= last - first) to = from + 0.1 * (last - first);  // a window to move
        const double step = c.playback.days_per_second * kDay * seconds;
        from += step;
        to += step;
        if (from > last) {
          if (c.playback.loop) {
            to = first + (to - from);
            from = first;
          } else {
            to -= from - last;
            from = last;
            c.playback.playing = false;
          }
        }
        d.filter.from = from;
        d.filter.to = to;
        changed(app, name);
      }
    }
    if (std::optional<DensityOutcome> outcome = c.job->poll())
      take(app, name, c, std::move(*outcome));
  }
}

void SeismicState::frame(App& app) {
  const auto now = std::chrono::steady_clock::now();
  const double seconds =
      last_frame_ ? std::chrono::duration<double>(now - *last_frame_).count() : 0.0;
  last_frame_ = now;
  tick(app, std::min(seconds, 0.25));  // a stalled frame does not jump the window
}

void SeismicState::finish(App& app) {
  for (auto& [name, c] : controls_) {
    c.job->wait();
    if (std::optional<DensityOutcome> outcome = c.job->poll())
      take(app, name, c, std::move(*outcome));
  }
}

}  // namespace adit::gui
