#include "core/seismic/event_selection.h"

#include <adit/error.h>

#include <cmath>

namespace adit::core::seismic {
namespace {

const Field* scalar_attribute(const PointSet& points, const std::string& name) {
  const Field* f = points.attributes.find(name);
  if (!f || f->kind != FieldKind::Scalar || f->values.size() != points.positions.size())
    return nullptr;
  return f;
}

const Field& needed(const PointSet& events, const std::string& name, const char* why) {
  const Field* f = scalar_attribute(events, name);
  if (!f) throw Error("the events have no '" + name + "' attribute, needed " + why);
  return *f;
}

}  // namespace

bool passes_filter(const EventFilter& filter, const Field* time, const Field* magnitude,
                   std::size_t i) {
  if (time) {
    const double t = time->values[i];
    if (std::isnan(t) || (filter.from && t < *filter.from) || (filter.to && t > *filter.to))
      return false;
  }
  if (magnitude) {
    const double m = magnitude->values[i];
    if (std::isnan(m) || (filter.min_magnitude && m < *filter.min_magnitude) ||
        (filter.max_magnitude && m > *filter.max_magnitude))
      return false;
  }
  return true;
}

std::vector<std::size_t> selected_events(const PointSet& events, const EventFilter& filter) {
  const Field* time =
      filter.from || filter.to ? &needed(events, "time", "for the time window") : nullptr;
  const Field* magnitude = filter.min_magnitude || filter.max_magnitude
                               ? &needed(events, "magnitude", "for the magnitude range")
                               : nullptr;
  std::vector<std::size_t> out;
  out.reserve(events.positions.size());
  for (std::size_t i = 0; i < events.positions.size(); ++i)
    if (passes_filter(filter, time, magnitude, i)) out.push_back(i);
  return out;
}

bool is_event_catalogue(const PointSet& points) {
  return scalar_attribute(points, "time") &&
         (scalar_attribute(points, "magnitude") || scalar_attribute(points, "energy"));
}

}  // namespace adit::core::seismic
