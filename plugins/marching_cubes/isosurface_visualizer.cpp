#include "isosurface_visualizer.h"

#include "isosurface.h"
#include "opening_clip.h"

#include <adit/viz/contour_bands.h>
#include <adit/viz/grid_sampler.h>
#include <adit/parameter_reading.h>
#include <adit/viz/scalar_source.h>
#include <adit/viz/stressed_walls.h>
#include <adit/viz/value_list.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::marching_cubes {
std::string IsosurfaceVisualizer::description() const {
  return "Surfaces of constant value through the grid; in voxels crossing an opening's wall the "
         "values inside the opening are extrapolated from the rock so the surface meets the wall, and "
         "the surface is clipped exactly at the walls (when the input has them) so none of it lies in an opening.";
}

std::vector<ParamDesc> IsosurfaceVisualizer::parameters() const {
  return {text_param("field", "sigma1", "Scalar to show: sigma1, sigma3, max_shear, strength_factor, sxx, ... or any grid field."),
          text_param("values", "", "Iso values separated by commas; empty: 'count' values spread over the field's range."),
          integer_param("count", 1, 1, 64, "How many evenly spaced iso values to use when 'values' is empty."),
          text_param("grid", "", "Name of the grid result; empty: the first grid."),
          real_param("opacity", 0.5, "", "Opacity of the surfaces (1 = opaque).", 0, 1),
          boolean_param("clip", true, "Clip the surfaces at the excavation walls, so nothing is drawn inside an opening.")};
}

RenderGeometry IsosurfaceVisualizer::build(const VisualInput& input, const ParamValues& params,
                                           Progress& progress) const {
  const ParameterReader param(*this, params);
  const Grid3D& grid = viz::select_grid(input, param.text("grid"));
  const viz::GridSampler sampler(grid);
  const std::string field = param.text("field");
  const auto source = viz::ScalarSource::resolve(grid.fields, field, grid.point_count(), "grid '" + grid.name + "'");

  // Rock values as they are; opening points next to rock extrapolated; the
  // rest NaN (their voxels are skipped).
  std::vector<double> values(grid.point_count());
  std::vector<double> rock_values;
  rock_values.reserve(values.size());
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) {
        const std::size_t n = grid.index(i, j, k);
        values[n] = sampler.value_or_extrapolated(i, j, k, source);
        if (!sampler.masked(n)) rock_values.push_back(values[n]);
      }
  const auto [lo, hi] = viz::finite_range(rock_values);

  std::vector<double> isos = viz::parse_value_list(param.text("values"), "parameter 'values'");
  if (isos.empty()) {
    const long long count = param.integer("count");  // 1 to 64, as described
    for (long long n = 0; n < count; ++n) isos.push_back(lo + (hi - lo) * (n + 1.0) / (count + 1.0));
  }
  const double opacity = param.real("opacity");
  const std::vector<TriangleSurface> walls = param.boolean("clip") ? viz::stressed_walls(input) : std::vector<TriangleSurface>{};

  ScalarVolume volume;
  volume.dims = grid.dims;
  volume.origin = grid.origin;
  volume.spacing = grid.spacing;
  volume.values = values.data();
  volume.mask = grid.mask.empty() ? nullptr : grid.mask.data();

  RenderGeometry out;
  out.scalar_name = source.name();
  out.scalar_unit = source.unit();
  out.scalar_min = static_cast<float>(lo);
  out.scalar_max = static_cast<float>(hi);
  for (double iso : isos) {
    RenderMesh mesh = extract_isosurface(volume, iso, progress);
    mesh.scalars.assign(mesh.positions.size(), static_cast<float>(iso));
    mesh.opacity = static_cast<float>(std::clamp(opacity, 0.0, 1.0));
    progress.check();
    clip_to_rock(mesh, walls);
    out.triangle_meshes.push_back(std::move(mesh));
  }
  progress.report(1.0, "isosurface");
  return out;
}

}  // namespace adit::marching_cubes

ADIT_PLUGIN("adit.marching_cubes", "Isosurfaces by marching cubes", "1.1.0", "visualizer") {
  registrar.add<adit::marching_cubes::IsosurfaceVisualizer>();
}
