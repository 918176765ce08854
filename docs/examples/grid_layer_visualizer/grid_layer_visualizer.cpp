// One horizontal layer of grid points as a coloured sheet: the grid's points
// at height index `layer` joined two triangles per cell, each vertex carrying
// a scalar (sigma1, max_shear, strength_factor, ... as the bundled
// visualizers name them). Points inside an opening have no value, so the
// cells touching them are left out. Everything but the loop over the layer
// comes from the SDK: <adit/parameter_reading.h> for the parameters and the
// support library Adit::viz for picking the grid, reading the scalar and
// contouring.
#include <adit/parameter_reading.h>
#include <adit/plugin.h>
#include <adit/viz/contour_mesh.h>
#include <adit/viz/grid_sampler.h>
#include <adit/viz/scalar_source.h>
#include <adit/viz/value_list.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace grid_layer {

class GridLayer : public adit::Visualizer {
 public:
  std::string id() const override { return "example.visualizer.grid_layer"; }
  std::string name() const override { return "Grid layer (example)"; }
  std::string description() const override {
    return "One horizontal layer of grid points as a sheet of triangles coloured by a scalar.";
  }

  std::vector<adit::ParamDesc> parameters() const override {
    using namespace adit;
    return {text_param("field", "sigma1", "Scalar to show: sigma1, sigma3, max_shear, strength_factor, ..."),
            integer_param("layer", 0, 0, 100000, "Height index of the layer (0: the lowest)."),
            choice_param("mode", "bands", {"bands", "smooth"}, "Discrete filled bands or smoothly varying colours."),
            integer_param("count", 10, 1, 256, "Number of contour intervals."),
            text_param("grid", "", "Name of the grid result; empty: the first grid.")};
  }

  adit::RenderGeometry build(const adit::VisualInput& input, const adit::ParamValues& params,
                             adit::Progress& progress) const override {
    using namespace adit;
    const ParameterReader param(*this, params);
    const Grid3D& grid = viz::select_grid(input, param.text("grid"));
    const viz::GridSampler sampler(grid);  // checks dims, spacing and mask
    const long long k = param.integer("layer");
    if (k >= grid.dims[2])
      throw Error("example.visualizer.grid_layer: layer " + std::to_string(k) + " is past the top of grid '" + grid.name + "' (" +
                  std::to_string(grid.dims[2]) + " layers)");
    const auto source = viz::ScalarSource::resolve(grid.fields, param.text("field"), grid.point_count(),
                                                   "grid '" + grid.name + "'");

    std::vector<Vec3> positions;
    std::vector<double> values;
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) {
        const std::size_t n = grid.index(i, j, static_cast<int>(k));
        positions.push_back(grid.point(i, j, static_cast<int>(k)));
        values.push_back(sampler.masked(n) ? std::numeric_limits<double>::quiet_NaN() : source.at(n));
      }
    std::vector<std::uint32_t> corners;
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * grid.dims[0] + i); };
    for (int j = 0; j + 1 < grid.dims[1]; ++j) {
      progress.check();
      for (int i = 0; i + 1 < grid.dims[0]; ++i)
        corners.insert(corners.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }

    const auto [lo, hi] = viz::finite_range(values);
    const viz::ContourLevels levels(lo, hi, static_cast<int>(param.integer("count")));
    const viz::ContourMode mode = param.choice("mode") == "smooth" ? viz::ContourMode::Smooth : viz::ContourMode::Bands;
    const std::vector<Vec3> up{Vec3{0, 0, 1}};
    RenderGeometry out;
    out.scalar_name = source.name();
    out.scalar_unit = source.unit();
    out.scalar_min = static_cast<float>(lo);
    out.scalar_max = static_cast<float>(hi);
    out.triangle_meshes.emplace_back();
    viz::contour_triangles({positions, up, values, corners.data(), corners.size() / 3}, levels, mode,
                           out.triangle_meshes.back(), nullptr);
    progress.report(1.0, "grid layer");
    return out;
  }
};

}  // namespace grid_layer

ADIT_PLUGIN("example.grid_layer", "Grid layer visualizer (example)", "1.0.0", "visualizer") {
  registrar.add<grid_layer::GridLayer>();
}
