// Which events of a catalogue pass a time window and magnitude range: the
// one rule the density grids and the event display share, so the events
// drawn are exactly those counted.
#pragma once

#include "core/seismic/event_density.h"

#include <adit/grid.h>

#include <cstddef>
#include <vector>

namespace adit::core::seismic {

// Event i passes when its time lies in [from, to] and its magnitude in
// [min, max] (bounds that are set; a NaN value fails a bound that is set).
// time / magnitude: the attributes, or null when the filter does not use them.
bool passes_filter(const EventFilter& filter, const Field* time, const Field* magnitude,
                   std::size_t i);

// The indices of the events that pass, in catalogue order. Throws
// adit::Error naming the attribute when a bound is set and the events lack
// the scalar attribute it needs ("time", "magnitude").
std::vector<std::size_t> selected_events(const PointSet& events, const EventFilter& filter);

// A point set is an event catalogue when it has a scalar "time" attribute and
// a "magnitude" or "energy" one (what the catalogue importers write); other
// point sets are scattered values.
bool is_event_catalogue(const PointSet& points);

}  // namespace adit::core::seismic
