#include "cutting_plane_visualizer.h"

#include "plane_section.h"

#include "core/scalars/contour_bands.h"
#include "core/scalars/param_access.h"
#include "core/scalars/value_list.h"

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::cutting_plane {
namespace {

Vec3 plane_normal(const ParamValues& params) {
  const std::string orientation = core::text_or(params, "orientation", "plan");
  if (orientation == "plan") return {0, 0, 1};
  if (orientation == "north-south") return {1, 0, 0};  // the plane runs north-south: its normal points east
  if (orientation == "east-west") return {0, 1, 0};
  if (orientation != "normal")
    throw Error("parameter 'orientation': '" + orientation + "' is not plan, north-south, east-west or normal");
  const Vec3 n{core::real_or(params, "normal_x", 0), core::real_or(params, "normal_y", 0),
               core::real_or(params, "normal_z", 1)};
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
  using namespace core;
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
  const Grid3D& grid = core::select_grid(input, core::text_or(params, "grid", ""));
  const core::GridSampler sampler(grid);
  const auto source = core::ScalarSource::resolve(grid.fields, core::text_or(params, "field", "sigma1"),
                                                  grid.point_count(), "grid '" + grid.name + "'");
  const Vec3 normal = plane_normal(params);
  std::vector<double> positions = core::parse_value_list(core::text_or(params, "positions", ""), "parameter 'positions'");
  if (positions.empty()) {
    const Vec3 centre = grid.origin + 0.5 * (grid.point(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1) - grid.origin);
    positions.push_back(dot(normal, centre));
  }
  double step = core::real_or(params, "step", 0);
  if (!(step > 0)) step = std::min({grid.spacing.x, grid.spacing.y, grid.spacing.z});
  const long long count = core::integer_or(params, "count", 10);
  if (count < 1 || count > 256) throw Error("parameter 'count' must be between 1 and 256");
  const std::string mode = core::text_or(params, "mode", "bands");
  if (mode != "bands" && mode != "smooth") throw Error("parameter 'mode': '" + mode + "' is not bands or smooth");
  const bool lines = core::boolean_or(params, "lines", false);
  const float opacity = static_cast<float>(std::clamp(core::real_or(params, "opacity", 1.0), 0.0, 1.0));

  std::vector<Section> sections;
  for (std::size_t n = 0; n < positions.size(); ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / positions.size(), "cutting planes");
    sections.push_back(cut(sampler, source, Plane{normal, positions[n]}, step));
  }
  std::vector<double> shown;
  for (const Section& s : sections) shown.insert(shown.end(), s.values.begin(), s.values.end());
  auto [lo, hi] = core::finite_range(shown);
  lo = core::optional_real(params, "min", lo);
  hi = core::optional_real(params, "max", hi);
  if (hi < lo) throw Error("contour range: max " + std::to_string(hi) + " is below min " + std::to_string(lo));
  const core::ContourLevels levels(lo, hi, static_cast<int>(count));

  RenderGeometry out;
  out.scalar_name = source.name();
  out.scalar_unit = source.unit();
  out.scalar_min = static_cast<float>(lo);
  out.scalar_max = static_cast<float>(hi);
  for (const Section& s : sections) {
    RenderMesh mesh, contour_lines;
    mesh.opacity = opacity;
    if (mode == "smooth") {
      // The section itself: shared vertices, interpolated values.
      mesh.positions = s.positions;
      mesh.normals.assign(s.positions.size(), normal);
      mesh.scalars.reserve(s.values.size());
      for (double v : s.values) mesh.scalars.push_back(static_cast<float>(v));
    } else {
      // Pieces own their corners: about 3.5 per triangle, a few more indices.
      const std::size_t corners = s.triangles.size() + s.triangles.size() / 6;
      mesh.positions.reserve(corners);
      mesh.normals.reserve(corners);
      mesh.scalars.reserve(corners);
      mesh.indices.reserve(s.triangles.size() + s.triangles.size() / 4);
    }
    for (std::size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
      core::ContourVertex corner[3];
      bool valid = true;
      for (int c = 0; c < 3; ++c) {
        const auto v = s.triangles[t + c];
        corner[c] = {s.positions[v], normal, s.values[v]};
        valid &= std::isfinite(s.values[v]);
      }
      if (!valid) continue;
      if (mode == "bands") core::append_banded_triangle(corner, levels, mesh);
      else mesh.indices.insert(mesh.indices.end(), {s.triangles[t], s.triangles[t + 1], s.triangles[t + 2]});
      if (lines) core::append_contour_segments(corner, levels, contour_lines);
    }
    out.triangle_meshes.push_back(std::move(mesh));
    if (lines) out.line_sets.push_back(std::move(contour_lines));
  }
  progress.report(1.0, "cutting planes");
  return out;
}

}  // namespace adit::cutting_plane

ADIT_PLUGIN("adit.cutting_plane", "Cutting planes through grid results", "1.0.0", "visualizer") {
  registrar.add<adit::cutting_plane::CuttingPlaneVisualizer>();
}
