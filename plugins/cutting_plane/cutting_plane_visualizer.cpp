#include "cutting_plane_visualizer.h"

#include "exact_section.h"
#include "plane_section.h"
#include "wall_values.h"

#include <adit/viz/contour_display.h>
#include <adit/error.h>
#include <adit/viz/scalar_source.h>
#include <adit/viz/stressed_walls.h>
#include <adit/parameter_reading.h>
#include <adit/viz/value_list.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>
#include <optional>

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

// The names a value computed from a point's stress and displacement can
// take (sigma1, max_shear, ux, ...), as opposed to fields only the grid has
// (strength_factor).
bool derivable_from_solution(const std::string& field) {
  FieldSet fields;
  fields.set({"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6, 0.0)});
  fields.set({"displacement", FieldKind::Vector, "m", std::vector<double>(3, 0.0)});
  try {
    viz::ScalarSource::resolve(fields, field, 1, "solution");
    return true;
  } catch (const Error&) {
    return false;
  }
}

// The field at each point: on a wall the wall's own (wall_values.h), else
// the solution's; NaN inside an opening.
std::vector<double> solution_values(const Solution& solution, const WallValues& on_walls, const std::string& field,
                                    const std::vector<Vec3>& points, Progress& progress) {
  std::vector<double> values(points.size(), std::nan(""));
  std::vector<Vec3> rock;
  std::vector<std::size_t> rock_index;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (const std::optional<double> wall = on_walls.at(points[i])) {
      values[i] = *wall;
    } else {
      rock.push_back(points[i]);
      rock_index.push_back(i);
    }
  }
  if (rock.empty()) return values;
  const std::vector<PointResult> results = solution.evaluate(rock, progress);
  const std::size_t n = rock.size();
  if (results.size() != n)
    throw Error("the solution gave " + std::to_string(results.size()) + " results for " + std::to_string(n) + " points");
  FieldSet fields;
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * n, 0.0)};
  Field displacement{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    if (results[i].inside) continue;
    std::copy(results[i].stress.begin(), results[i].stress.end(), stress.values.begin() + 6 * i);
    displacement.values[3 * i] = results[i].displacement.x;
    displacement.values[3 * i + 1] = results[i].displacement.y;
    displacement.values[3 * i + 2] = results[i].displacement.z;
  }
  fields.set(std::move(stress));
  fields.set(std::move(displacement));
  const auto source = viz::ScalarSource::resolve(fields, field, n, "the solution");
  for (std::size_t i = 0; i < n; ++i) values[rock_index[i]] = results[i].inside ? std::nan("") : source.at(i);
  return values;
}

}  // namespace

std::string CuttingPlaneVisualizer::description() const {
  return "Planes through the grid (plan, north-south, east-west or any normal) coloured by a scalar, with "
         "discrete contour bands. With the solution, a plane is cut exactly by the walls and valued at its "
         "own vertices (on a wall, the wall's own values), refined near the walls; otherwise it is interpolated trilinearly from the grid and "
         "its openings follow the grid.";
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
      real_param("step", 0, "m", "Sampling step in the plane (direct: the largest starting triangle edge); 0: the smallest grid spacing.", 0),
      choice_param("evaluation", "auto", {"auto", "grid", "direct"},
                   "direct: cut exactly by the walls, values from the solution at the plane's own vertices "
                   "(needs the solution: adit render or adit viz on a model, the desktop program after an "
                   "analysis); grid: interpolated from the grid, fast while sweeping; auto: direct when the "
                   "solution is there and the field comes from stresses or displacements."),
      real_param("tolerance", 0.02, "",
                 "Direct evaluation: triangles within two steps of a wall are split until splitting changes a "
                 "value by less than this fraction of the plane's range.", 1e-6, 1),
      text_param("grid", "", "Name of the grid result; empty: the first grid."),
      choice_param("colouring", "map", {"map", "hsv_confidence"},
                   "map: the colour map of the field's bar; hsv_confidence: velocity with confidence, each "
                   "contour interval one of six hues (red, yellow, green, cyan, blue, magenta, cycling) at the "
                   "saturation of the cell's mean corner confidence (1 the pure hue, 0 white, no lines)."),
      text_param("confidence_field", "confidence",
                 "colouring = hsv_confidence: the grid field of confidences, 0 to 1."),
      real_param("opacity", 1.0, "", "Opacity of the planes (1 = opaque).", 0, 1)};
}

RenderGeometry CuttingPlaneVisualizer::build(const VisualInput& input, const ParamValues& params,
                                             Progress& progress) const {
  return build_planes(input, nullptr, params, progress);
}

RenderGeometry CuttingPlaneVisualizer::build(const VisualInput& input, const Solution& solution,
                                             const ParamValues& params, Progress& progress) const {
  return build_planes(input, &solution, params, progress);
}

RenderGeometry CuttingPlaneVisualizer::build_planes(const VisualInput& input, const Solution* solution,
                                                    const ParamValues& params, Progress& progress) const {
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
  if (param.choice("colouring") == "hsv_confidence") {
    // The host colours the bands (render/confidence_layers.h); here only
    // what it needs is checked: bands, and the confidences in this grid.
    if (display.mode != viz::ContourMode::Bands)
      throw Error("colouring=hsv_confidence needs mode=bands: each interval takes one hue");
    const std::string confidence = param.text("confidence_field");
    if (!grid.fields.find(confidence))
      throw Error("parameter 'confidence_field': grid '" + grid.name + "' has no field '" + confidence + "'");
  }

  const std::string field = param.text("field");
  const std::string evaluation = param.choice("evaluation");
  bool direct = false;
  if (evaluation == "direct") {
    if (!solution)
      throw Error("evaluation=direct needs the solution, which results read from files do not have; solve the "
                  "model here (adit render / adit viz on the .adit file) or use evaluation=grid");
    if (!derivable_from_solution(field))
      throw Error("evaluation=direct: field '" + field + "' does not come from stresses or displacements; use "
                  "evaluation=grid");
    direct = true;
  } else if (evaluation == "auto") {
    direct = solution && derivable_from_solution(field);
  }
  const std::vector<TriangleSurface> walls = direct ? viz::stressed_walls(input) : std::vector<TriangleSurface>{};
  const WallValues on_walls(walls, field);
  const Vec3 box_lo = grid.origin, box_hi = grid.point(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1);
  ExactSectionOptions exact;
  exact.max_edge = step;
  exact.min_edge = step / 128;
  exact.near_wall = 2 * step;
  exact.tolerance = param.real("tolerance");

  thread_local std::vector<Section> sections;  // storage reused from refresh to refresh
  sections.resize(positions.size());
  for (std::size_t n = 0; n < positions.size(); ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / positions.size(), "cutting planes");
    const Plane plane{normal, positions[n]};
    if (direct) {
      cut_exact(walls, plane, box_lo, box_hi,
                [&](const std::vector<Vec3>& points) {
                  return solution_values(*solution, on_walls, field, points, progress);
                },
                exact, sections[n]);
    } else {
      cut(sampler, source, plane, step, sections[n]);
    }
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

ADIT_PLUGIN("adit.cutting_plane", "Cutting planes through grid results", "1.2.0", "visualizer") {
  registrar.add<adit::cutting_plane::CuttingPlaneVisualizer>();
}
