// Seismic events on screen (issue 13 section 2): every event of a
// catalogue that passes the time window and magnitude range is a sphere,
// drawn by the engine as an impostor (render/sphere_set.h: one point per
// event, shaded as the exact sphere, so 100,000 events are a few draw
// calls and picking's ray-sphere test agrees with the picture), sized by
// magnitude or energy and coloured by any scalar attribute with its own
// colour bar. Events outside the filters are left out, not faded.
//
// Size laws (r_max = catalogue diagonal / 40, r_min = diagonal / 400):
//   magnitude  r = r_max * 10^((M - M_max) / 2)   (source radius ~ moment^(1/3),
//                                                   moment ~ 10^(1.5 M))
//   energy     r = r_max * (E / E_max)^(1/3)       (the same law in energy)
//   uniform    r = diagonal / 200
// clamped to [r_min, r_max]; a NaN value gets r_min. The largest event and
// the range are those of the whole catalogue, so sizes and colours stay put
// while the time window moves.
//
// Colours: "time" as days since the catalogue's first event; "energy" as
// log10 of joules (energies span many decades); any other attribute as is.
#pragma once

#include "core/document/document.h"
#include "core/seismic/event_density.h"
#include "render/colour_map.h"
#include "render/picking.h"
#include "render/scene.h"

#include <adit/grid.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace adit::render {

enum class EventSize { Magnitude, Energy, Uniform };
// "magnitude", "energy", "none" (uniform); nullopt for any other text.
std::optional<EventSize> parse_event_size(const std::string& text);
const char* event_size_name(EventSize size);

// Empty colour_by / no size_by: magnitude when the catalogue has it, else
// energy (else time for the colour, uniform for the size).
struct EventDisplay {
  std::string colour_by;  // an attribute: magnitude, energy, time, ...
  std::optional<EventSize> size_by;
  core::seismic::EventFilter filter;  // time window (s since 1970) and magnitude range
  ColourMapId colour_map = ColourMapId::Plasma;
};

// How every event catalogue of a document is shown: per dataset name, or
// the defaults.
struct EventDisplayOptions {
  EventDisplay defaults;
  std::map<std::string, EventDisplay> per_dataset;
  const EventDisplay& of(const std::string& dataset) const {
    const auto it = per_dataset.find(dataset);
    return it == per_dataset.end() ? defaults : it->second;
  }
};

// The sphere layer of one catalogue and which event each sphere is.
struct EventGlyphs {
  SceneLayer layer;
  std::vector<std::size_t> events;  // catalogue index per sphere
  std::size_t total = 0;            // events in the catalogue
};

// Throws adit::Error naming the attribute when colour_by is not a scalar
// attribute of the events, or a filter needs an attribute they lack.
EventGlyphs event_glyphs(const PointSet& events, const EventDisplay& display,
                         const std::string& name);

// What an automatic choice stands for with these events.
std::string colour_attribute(const PointSet& events, const EventDisplay& display);
EventSize size_law(const PointSet& events, const EventDisplay& display);

// Radius of event i by the size law above (the catalogue's own extent and
// largest event).
std::vector<double> event_radii(const PointSet& events, EventSize size);

// What colour_by shows: the colour bar's title and unit and each event's
// value (NaN where the attribute is NaN).
struct EventColouring {
  std::string title, unit;
  std::vector<double> values;
};
EventColouring event_colouring(const PointSet& events, const std::string& colour_by);

// Scalar attributes an event can be coloured by, in catalogue order.
std::vector<std::string> colourable_attributes(const PointSet& events);

// An event under a ray: the nearest sphere that a shown event draws.
struct EventPick {
  std::string dataset;
  std::size_t event = 0;
  Vec3 position;
  double distance = 0.0;  // along the ray to the sphere
  // Every column: "id", "time" (ISO date-time), "magnitude", "energy", ...,
  // then "x", "y", "z" (model coordinates, to the millimetre).
  std::vector<std::pair<std::string, std::string>> attributes;
};
std::optional<EventPick> pick_event(const core::Document& document,
                                    const EventDisplayOptions& options, const Ray& ray);
std::vector<std::pair<std::string, std::string>> event_attributes(const PointSet& events,
                                                                  std::size_t i);

}  // namespace adit::render
