#include "wall_contours_visualizer.h"

#include "surface_values.h"

#include <adit/viz/contour_display.h>
#include <adit/parameter_reading.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::wall_contours {

std::string WallContoursVisualizer::description() const {
  return "Contours of a scalar on the excavation walls: discrete filled bands (triangles split at the "
         "contour levels) or smooth colours, with optional contour lines.";
}

std::vector<ParamDesc> WallContoursVisualizer::parameters() const {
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
  const ParameterReader param(*this, params);
  const std::string field = param.text("field");
  const std::string only = param.text("surface");
  std::vector<const TriangleSurface*> surfaces;
  for (const TriangleSurface& s : input.surfaces)
    if (only.empty() || s.name == only || s.layer == only) surfaces.push_back(&s);
  if (surfaces.empty())
    throw Error(only.empty() ? std::string("the input has no excavation surfaces")
                             : "no surface or layer named '" + only + "'");
  const viz::ContourDisplay display = viz::contour_display(param);

  std::string unit;
  std::vector<std::vector<double>> values;
  std::vector<double> all;
  for (const TriangleSurface* s : surfaces) {
    values.push_back(vertex_values(*s, field, unit));
    all.insert(all.end(), values.back().begin(), values.back().end());
  }
  const auto [lo, hi] = viz::finite_range(all);
  const viz::ContourLevels levels = viz::contour_levels(param, lo, hi, display.count);

  RenderGeometry out;
  out.scalar_name = field;
  out.scalar_unit = unit;
  out.scalar_min = static_cast<float>(levels.levels().front());
  out.scalar_max = static_cast<float>(levels.levels().back());
  for (std::size_t n = 0; n < surfaces.size(); ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / surfaces.size(), "wall contours");
    const TriangleSurface& s = *surfaces[n];
    const std::vector<Vec3> normals = vertex_normals(s);
    RenderMesh mesh, contour_lines;
    mesh.opacity = display.opacity;
    static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t), "triangles are read as a flat index array");
    const viz::ScalarTriangles triangles{s.vertices, normals, values[n], s.triangles.empty() ? nullptr : s.triangles[0].data(),
                                          s.triangles.size()};
    viz::contour_triangles(triangles, levels, display.mode, mesh, display.lines ? &contour_lines : nullptr);
    out.triangle_meshes.push_back(std::move(mesh));
    if (display.lines) out.line_sets.push_back(std::move(contour_lines));
  }
  progress.report(1.0, "wall contours");
  return out;
}

}  // namespace adit::wall_contours

ADIT_PLUGIN("adit.wall_contours", "Contours on excavation walls", "1.0.0", "visualizer") {
  registrar.add<adit::wall_contours::WallContoursVisualizer>();
}
