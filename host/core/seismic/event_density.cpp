#include "core/seismic/event_density.h"

#include "core/seismic/event_selection.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::core::seismic {

std::string density_field_name(DensityQuantity quantity) {
  return quantity == DensityQuantity::Energy ? "energy_density" : "event_density";
}
std::string density_unit(DensityQuantity quantity) {
  return quantity == DensityQuantity::Energy ? "J/m^3" : "1/m^3";
}

namespace {

const Field& attribute(const PointSet& events, const std::string& name, const std::string& why) {
  const Field* f = events.attributes.find(name);
  if (!f || f->kind != FieldKind::Scalar || f->values.size() != events.positions.size())
    throw Error("the events have no '" + name + "' attribute, needed " + why);
  return *f;
}

}  // namespace

DensityResult event_density(const PointSet& events, const GridSpec& box,
                            const DensityOptions& options, Progress& progress) {
  const double size[3] = {box.size.x, box.size.y, box.size.z};
  for (int a = 0; a < 3; ++a)
    if (!(size[a] > 0) || box.cells[a] < 1)
      throw Error(
          "the density grid needs a size > 0 and at least one cell along every axis (axis " +
          std::string(1, "xyz"[a]) + " has size " + std::to_string(size[a]) + " and " +
          std::to_string(box.cells[a]) + " cells)");
  const Field* time = options.filter.from || options.filter.to
                          ? &attribute(events, "time", "for the time window (--from, --to)")
                          : nullptr;
  const Field* magnitude = options.filter.min_magnitude || options.filter.max_magnitude
                               ? &attribute(events, "magnitude", "for the magnitude range")
                               : nullptr;
  const Field* energy = options.quantity == DensityQuantity::Energy
                            ? &attribute(events, "energy", "for the energy density (J)")
                            : nullptr;

  const Vec3 spacing{size[0] / box.cells[0], size[1] / box.cells[1], size[2] / box.cells[2]};
  DensityResult result;
  result.cell_volume = spacing.x * spacing.y * spacing.z;
  const bool count = options.method == DensityMethod::Count;
  Grid3D& grid = result.grid;
  grid.name = density_field_name(options.quantity);
  grid.spacing = spacing;
  grid.origin = count ? box.origin + 0.5 * spacing : box.origin;
  for (int a = 0; a < 3; ++a) grid.dims[a] = box.cells[a] + (count ? 0 : 1);
  grid.mask.assign(grid.point_count(), 0);
  std::vector<double> sum(grid.point_count(), 0.0);

  const double lo[3] = {box.origin.x, box.origin.y, box.origin.z};
  const double h[3] = {spacing.x, spacing.y, spacing.z};
  for (std::size_t i = 0; i < events.positions.size(); ++i) {
    if ((i & 65535) == 0) {
      progress.check();
      progress.report(static_cast<double>(i) / static_cast<double>(events.positions.size()),
                      "binning events");
    }
    if (!passes_filter(options.filter, time, magnitude, i)) {
      ++result.filtered;
      continue;
    }
    const Vec3 p = events.positions[i];
    const double q[3] = {p.x, p.y, p.z};
    int cell[3];
    double local[3];  // position inside the cell, 0..1 along each axis
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const double u = (q[a] - lo[a]) / h[a];
      if (!(u >= 0 && u <= box.cells[a])) {
        inside = false;
        break;
      }
      cell[a] =
          std::min(static_cast<int>(u), box.cells[a] - 1);  // the far face belongs to the last cell
      local[a] = u - cell[a];
    }
    if (!inside) {
      ++result.outside;
      continue;
    }
    double weight = 1.0;
    if (energy) {
      weight = energy->values[i];
      if (std::isnan(weight)) {  // a NaN cell in the catalogue: left out, and counted
        ++result.without_energy;
        continue;
      }
      if (!(weight >= 0))
        throw Error("event #" + std::to_string(i) + " has a negative energy (" +
                    std::to_string(weight) + " J)");
    }
    ++result.inside;
    result.total += weight;
    if (count) {
      sum[grid.index(cell[0], cell[1], cell[2])] += weight;
      continue;
    }
    // Inverse-distance weights to the cell's 8 vertices, normalised; an
    // event on a vertex gives it everything.
    double w[8], w_sum = 0;
    int on_vertex = -1;
    for (int v = 0; v < 8; ++v) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = (((v >> a) & 1) ? 1.0 - local[a] : local[a]) * h[a];
        d2 += d * d;
      }
      if (d2 == 0) on_vertex = v;
      w[v] = d2 > 0 ? 1.0 / std::sqrt(d2) : 0.0;
      w_sum += w[v];
    }
    for (int v = 0; v < 8; ++v) {
      const double share = on_vertex >= 0 ? (v == on_vertex ? 1.0 : 0.0) : w[v] / w_sum;
      sum[grid.index(cell[0] + (v & 1), cell[1] + ((v >> 1) & 1), cell[2] + ((v >> 2) & 1))] +=
          weight * share;
    }
  }
  for (double& s : sum) s /= result.cell_volume;
  grid.fields.set({grid.name, FieldKind::Scalar, density_unit(options.quantity), std::move(sum)});
  progress.report(1.0, "binning events");
  return result;
}

}  // namespace adit::core::seismic
