// Event and energy density of a seismic catalogue on a grid box (issue 13
// section 3). Two methods:
//   count       events in a cell / cell volume, at the cell centres
//               (cells[0] x cells[1] x cells[2] points)
//   distribute  each event's weight spread over the 8 vertices of its cell
//               with inverse-distance weights normalised to sum to one,
//               totals / cell volume ((cells + 1) points per axis)
// Either way sum(density) * cell volume is the number (or the energy) of
// the events inside the box that pass the filters.
#pragma once

#include "core/model/model.h"

#include <adit/grid.h>
#include <adit/progress.h>

#include <optional>
#include <string>

namespace adit::core::seismic {

enum class DensityMethod { Count, Distribute };
enum class DensityQuantity { Events, Energy };  // 1/m^3, or J/m^3 from the "energy" attribute

struct EventFilter {
  std::optional<double> from, to;                      // the "time" attribute, s (inclusive)
  std::optional<double> min_magnitude, max_magnitude;  // the "magnitude" attribute (inclusive)
};

struct DensityOptions {
  DensityMethod method = DensityMethod::Count;
  DensityQuantity quantity = DensityQuantity::Events;
  EventFilter filter;
};

struct DensityResult {
  Grid3D grid;                     // one scalar field, "event_density" or "energy_density"
  std::size_t inside = 0;          // events that passed the filters and lie in the box
  std::size_t outside = 0;         // passed the filters, outside the box
  std::size_t filtered = 0;        // left out by the time or magnitude filter
  std::size_t without_energy = 0;  // inside, left out of the energy density: energy NaN
  double total = 0;                // their number or energy (J): sum(density) * cell volume
  double cell_volume = 0;          // m^3
};

// box: every axis with a size > 0 and at least one cell. Events on the
// box's far faces are inside. Throws adit::Error when the box is flat, a
// filter needs an attribute the events lack (naming it), or an event's
// energy is negative; events with a NaN energy are left out of the energy
// density and counted.
DensityResult event_density(const PointSet& events, const GridSpec& box,
                            const DensityOptions& options, Progress& progress);

// "event_density" / "energy_density" and its unit "1/m^3" / "J/m^3".
std::string density_field_name(DensityQuantity quantity);
std::string density_unit(DensityQuantity quantity);

}  // namespace adit::core::seismic
