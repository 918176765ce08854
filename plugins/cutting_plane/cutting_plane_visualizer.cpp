#include "cutting_plane_visualizer.h"

#include "plane_section.h"

#include <adit/viz/contour_display.h>
#include <adit/parameter_reading.h>
#include <adit/viz/value_list.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::cutting_plane {
namespace {

Vec3 plane_normal(const ParameterReader& param) {
  const std::string orientation = param.choice("orientation");
  if (orientation == "plan") return {0, 0, 1};
  if (orientation == "north-south") return {1, 0, 0};  // the plane runs north-south: its normal points east
  if (orientation == "east-west") return {0, 1, 0};
  const Vec3 n{param.real("normal_x"), param.real("normal_y"), param.real("normal_z")};
  const double length = std::sqrt(dot(n, n));
  if (!(length > 0) || !std::isfinite(length)) throw Error("parameters 'normal_x/y/z': the normal must not be zero");
  return (1.0 / length) * n;
}

}  // namespace

std::string CuttingPlaneVisualizer::description() const {
  return "Planes through the grid (plan, north-south, east-west or any normal) coloured by a scalar "
         "interpolated trilinearly, with discrete contour bands; openings are cut out.";
}

std::vector<ParamDesc> CuttingPlaneVisualizer::parameters() const {
  return {
      text_param("field", "sigma1", "Scalar to show: sigma1, sigma3, max_shear, strength_factor, sxx, ... or any grid field."),
      choice_param("orientation", "plan", {"plan", "north-south", "east-west", "normal"},
                   "Plane orientation; 'normal' uses normal_x, normal_y, normal_z."),
      real_param("normal_x", 0, "", "Plane normal, x (east) component, for orientation 'normal'."),
      real_param("normal_y", 0, "", "Plane normal, y (north) component, for orientation 'normal'."),
      real_param("normal_z", 1, "", "Plane normal, z (up) component, for orientation 'normal'."),
      text_param("positions", "",
                 "Plane positions along the normal (plan: elevation z; north-south: x; east-west: y), "
                 "comma separated for several planes; empty: through the grid centre."),
      integer_param("count", 10, 1, 256, "Number of contour intervals."),
      text_param("min", "", "Lower end of the contour range; empty: the smallest value shown."),
      text_param("max", "", "Upper end of the contour range; empty: the largest value shown."),
      choice_param("mode", "bands", {"bands", "smooth"}, "Discrete filled bands or smoothly varying colours."),
      boolean_param("lines", false, "Draw contour lines at the interval boundaries."),
      real_param("step", 0, "m", "Sampling step in the plane; 0: the smallest grid spacing.", 0),
      text_param("grid", "", "Name of the grid result; empty: the first grid."),
      real_param("opacity", 1.0, "", "Opacity of the planes (1 = opaque).", 0, 1)};
}

RenderGeometry CuttingPlaneVisualizer::build(const VisualInput& input, const ParamValues& params,
                                             Progress& progress) const {
  const ParameterReader param(*this, params);
  const Grid3D& grid = viz::select_grid(input, param.text("grid"));
  const viz::GridSampler sampler(grid);
  const auto source = viz::ScalarSource::resolve(grid.fields, param.text("field"),
                                                  grid.point_count(), "grid '" + grid.name + "'");
  const Vec3 normal = plane_normal(param);
  std::vector<double> positions = viz::parse_value_list(param.text("positions"), "parameter 'positions'");
  if (positions.empty()) {
    const Vec3 centre = grid.origin + 0.5 * (grid.point(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1) - grid.origin);
    positions.push_back(dot(normal, centre));
  }
  double step = param.real("step");
  if (!(step > 0)) step = std::min({grid.spacing.x, grid.spacing.y, grid.spacing.z});
  const viz::ContourDisplay display = viz::contour_display(param);

  thread_local std::vector<Section> sections;  // storage reused from refresh to refresh
  sections.resize(positions.size());
  for (std::size_t n = 0; n < positions.size(); ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / positions.size(), "cutting planes");
    cut(sampler, source, Plane{normal, positions[n]}, step, sections[n]);
  }
  // Smallest and largest finite value over every plane; {0, 1} when there
  // is none, as viz::finite_range gives.
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t n = 0; n < positions.size(); ++n)
    for (double v : sections[n].values)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (lo > hi) lo = 0.0, hi = 1.0;
  const viz::ContourLevels levels = viz::contour_levels(param, lo, hi, display.count);

  RenderGeometry out;
  out.scalar_name = source.name();
  out.scalar_unit = source.unit();
  out.scalar_min = static_cast<float>(levels.levels().front());
  out.scalar_max = static_cast<float>(levels.levels().back());
  const std::vector<Vec3> plane_normal_only{normal};
  for (std::size_t n = 0; n < positions.size(); ++n) {
    const Section& s = sections[n];
    RenderMesh mesh, contour_lines;
    mesh.opacity = display.opacity;
    const viz::ScalarTriangles triangles{s.positions, plane_normal_only, s.values, s.triangles.data(),
                                          s.triangles.size() / 3};
    viz::contour_triangles(triangles, levels, display.mode, mesh, display.lines ? &contour_lines : nullptr);
    out.triangle_meshes.push_back(std::move(mesh));
    if (display.lines) out.line_sets.push_back(std::move(contour_lines));
  }
  progress.report(1.0, "cutting planes");
  return out;
}

}  // namespace adit::cutting_plane

ADIT_PLUGIN("adit.cutting_plane", "Cutting planes through grid results", "1.0.0", "visualizer") {
  registrar.add<adit::cutting_plane::CuttingPlaneVisualizer>();
}
