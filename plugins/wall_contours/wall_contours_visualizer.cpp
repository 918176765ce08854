#include "wall_contours_visualizer.h"

#include "surface_values.h"

#include "core/scalars/contour_bands.h"
#include "core/scalars/param_access.h"

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::wall_contours {

std::string WallContoursVisualizer::description() const {
  return "Contours of a scalar on the excavation walls: discrete filled bands (triangles split at the "
         "contour levels) or smooth colours, with optional contour lines.";
}

std::vector<ParamDesc> WallContoursVisualizer::parameters() const {
  using namespace core;
  return {text_param("field", "sigma1", "Scalar to show: sigma1, sigma3, max_shear, strength_factor, ... or any surface field."),
          integer_param("count", 10, 1, 256, "Number of contour intervals."),
          text_param("min", "", "Lower end of the contour range; empty: the smallest value shown."),
          text_param("max", "", "Upper end of the contour range; empty: the largest value shown."),
          choice_param("mode", "bands", {"bands", "smooth"}, "Discrete filled bands or smoothly varying colours."),
          boolean_param("lines", false, "Draw contour lines at the interval boundaries."),
          text_param("surface", "", "Only the surface with this name or layer; empty: every surface."),
          real_param("opacity", 1.0, "", "Opacity of the walls (1 = opaque).", 0, 1)};
}

RenderGeometry WallContoursVisualizer::build(const VisualInput& input, const ParamValues& params,
                                             Progress& progress) const {
  const std::string field = core::text_or(params, "field", "sigma1");
  const std::string only = core::text_or(params, "surface", "");
  std::vector<const TriangleSurface*> surfaces;
  for (const TriangleSurface& s : input.surfaces)
    if (only.empty() || s.name == only || s.layer == only) surfaces.push_back(&s);
  if (surfaces.empty())
    throw Error(only.empty() ? std::string("the input has no excavation surfaces")
                             : "no surface or layer named '" + only + "'");
  const long long count = core::integer_or(params, "count", 10);
  if (count < 1 || count > 256) throw Error("parameter 'count' must be between 1 and 256");
  const std::string mode = core::text_or(params, "mode", "bands");
  if (mode != "bands" && mode != "smooth") throw Error("parameter 'mode': '" + mode + "' is not bands or smooth");
  const bool lines = core::boolean_or(params, "lines", false);
  const float opacity = static_cast<float>(std::clamp(core::real_or(params, "opacity", 1.0), 0.0, 1.0));

  std::string unit;
  std::vector<std::vector<double>> values;
  std::vector<double> all;
  for (const TriangleSurface* s : surfaces) {
    values.push_back(vertex_values(*s, field, unit));
    all.insert(all.end(), values.back().begin(), values.back().end());
  }
  auto [lo, hi] = core::finite_range(all);
  lo = core::optional_real(params, "min", lo);
  hi = core::optional_real(params, "max", hi);
  if (hi < lo) throw Error("contour range: max " + std::to_string(hi) + " is below min " + std::to_string(lo));
  const core::ContourLevels levels(lo, hi, static_cast<int>(count));

  RenderGeometry out;
  out.scalar_name = field;
  out.scalar_unit = unit;
  out.scalar_min = static_cast<float>(lo);
  out.scalar_max = static_cast<float>(hi);
  for (std::size_t n = 0; n < surfaces.size(); ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / surfaces.size(), "wall contours");
    const TriangleSurface& s = *surfaces[n];
    const std::vector<Vec3> normals = vertex_normals(s);
    RenderMesh mesh, contour_lines;
    mesh.opacity = opacity;
    if (mode == "smooth") {
      mesh.positions = s.vertices;
      mesh.normals = normals;
      for (double v : values[n]) mesh.scalars.push_back(static_cast<float>(v));
    }
    for (const Triangle& tri : s.triangles) {
      core::ContourVertex corner[3];
      bool valid = true;
      for (int c = 0; c < 3; ++c) {
        corner[c] = {s.vertices[tri[c]], normals[tri[c]], values[n][tri[c]]};
        valid &= std::isfinite(corner[c].value);
      }
      if (!valid) continue;
      if (mode == "bands") core::append_banded_triangle(corner, levels, mesh);
      else mesh.indices.insert(mesh.indices.end(), {tri[0], tri[1], tri[2]});
      if (lines) core::append_contour_segments(corner, levels, contour_lines);
    }
    out.triangle_meshes.push_back(std::move(mesh));
    if (lines) out.line_sets.push_back(std::move(contour_lines));
  }
  progress.report(1.0, "wall contours");
  return out;
}

}  // namespace adit::wall_contours

ADIT_PLUGIN("adit.wall_contours", "Contours on excavation walls", "1.0.0", "visualizer") {
  registrar.add<adit::wall_contours::WallContoursVisualizer>();
}
