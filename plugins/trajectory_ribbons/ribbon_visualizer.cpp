#include "ribbon_visualizer.h"

#include "trajectory.h"

#include <adit/parameter_reading.h>
#include <adit/viz/value_list.h>

#include <adit/plugin.h>

#include <algorithm>
#include <cmath>

namespace adit::trajectory_ribbons {
namespace {

// Both halves of a trajectory joined into one polyline through the seed.
std::vector<TrajectoryPoint> full_trajectory(const TensorSampler& field, Vec3 seed, const TrajectorySettings& s) {
  // "Forward" is the sign of e1 nearest to up (then east): any fixed choice
  // keeps the output deterministic.
  std::vector<TrajectoryPoint> forward = trace(field, seed, {1e-3, 1e-6, 1}, s);
  if (forward.empty()) return forward;
  std::vector<TrajectoryPoint> backward = trace(field, seed, -1.0 * forward.front().principal.axes[0], s);
  std::vector<TrajectoryPoint> all;
  all.reserve(forward.size() + backward.size());
  for (auto it = backward.rbegin(); it != backward.rend(); ++it) {
    TrajectoryPoint p = *it;
    p.principal.axes[0] = -1.0 * p.principal.axes[0];  // travel direction of the joined line
    p.principal.axes[2] = -1.0 * p.principal.axes[2];
    all.push_back(p);
  }
  if (!all.empty()) all.pop_back();  // the seed again
  all.insert(all.end(), forward.begin(), forward.end());
  return all;
}

// A strip of two triangles per step: edges at +-width/2 along sigma2 (its
// sign kept continuous), vertex normals along sigma3, facing the normal.
void append_ribbon(const std::vector<TrajectoryPoint>& line, double width, RenderMesh& ribbon, RenderMesh& centre) {
  if (line.size() < 2) return;
  const auto first = static_cast<std::uint32_t>(ribbon.positions.size());
  const auto first_centre = static_cast<std::uint32_t>(centre.positions.size());
  Vec3 previous_side{0, 0, 0};
  for (std::size_t n = 0; n < line.size(); ++n) {
    const auto& ps = line[n].principal;
    Vec3 side = ps.axes[1];
    if (dot(side, previous_side) < 0) side = -1.0 * side;
    previous_side = side;
    const Vec3 normal = cross(ps.axes[0], side);  // +-sigma3, right-handed with travel and side
    const float s1 = static_cast<float>(ps.values[0]);
    for (double offset : {-0.5 * width, 0.5 * width}) {
      ribbon.positions.push_back(line[n].position + offset * side);
      ribbon.normals.push_back(normal);
      ribbon.scalars.push_back(s1);
    }
    centre.positions.push_back(line[n].position);
    centre.normals.push_back(normal);
    centre.scalars.push_back(s1);
  }
  for (std::uint32_t n = 0; n + 1 < line.size(); ++n) {
    const std::uint32_t l = first + 2 * n, r = l + 1, l2 = l + 2, r2 = l + 3;
    ribbon.indices.insert(ribbon.indices.end(), {l, r2, r, l, l2, r2});
    centre.indices.insert(centre.indices.end(), {first_centre + n, first_centre + n + 1});
  }
}

}  // namespace

std::string RibbonVisualizer::description() const {
  return "Ribbons following the major principal stress from seeds along a rake line: width along sigma2, "
         "normal along sigma3, coloured by sigma1; they stop at openings, the grid bounds and hydrostatic points.";
}

std::vector<ParamDesc> RibbonVisualizer::parameters() const {
  return {text_param("field", "stress", "Tensor field to follow."),
          text_param("start", "", "Rake line start 'x, y, z' (m); empty: the grid's west side at mid height."),
          text_param("end", "", "Rake line end 'x, y, z' (m); empty: the grid's east side at mid height."),
          integer_param("count", 10, 1, 10000, "Number of seeds, equally spaced along the rake line."),
          real_param("width", 0, "m", "Ribbon width; 0: half the smallest grid spacing.", 0),
          real_param("step", 0, "m", "Initial integration step; 0: half the smallest grid spacing.", 0),
          real_param("tolerance", 0, "m", "Position error allowed per step; 0: 1/1000 of the grid spacing.", 0),
          real_param("max_length", 0, "m", "Length traced each way from a seed; 0: twice the grid diagonal.", 0),
          real_param("hydrostatic", 0.01, "", "Stop where (sigma1 - sigma2) <= this times the largest |sigma|.", 0, 1),
          text_param("grid", "", "Name of the grid result (points along x, y and z); empty: the first such grid.")};
}

RenderGeometry RibbonVisualizer::build(const VisualInput& input, const ParamValues& params, Progress& progress) const {
  const ParameterReader param(*this, params);
  // Trajectories leave a flat section at once: only a volume will do.
  const Grid3D& grid = viz::select_volume_grid(input, param.text("grid"), "stress ribbons", false);
  const TensorSampler field(grid, param.text("field"));
  const double h = viz::smallest_spacing(grid);
  const Vec3 lo = grid.origin, hi = grid.point(grid.dims[0] - 1, grid.dims[1] - 1, grid.dims[2] - 1);
  const Vec3 mid = lo + 0.5 * (hi - lo);
  auto point = [&](const char* name, Vec3 fallback) {
    const std::vector<double> v = viz::parse_value_list(param.text(name), std::string("parameter '") + name + "'");
    if (v.empty()) return fallback;
    if (v.size() != 3) throw Error(std::string("parameter '") + name + "' needs three coordinates 'x, y, z'");
    return Vec3{v[0], v[1], v[2]};
  };
  const Vec3 start = point("start", {lo.x, mid.y, mid.z});
  const Vec3 end = point("end", {hi.x, mid.y, mid.z});
  const long long count = param.integer("count");  // 1 to 10000, as described
  auto positive_or = [&](const char* name, double fallback) {
    const double v = param.real(name);
    if (v < 0 || !std::isfinite(v)) throw Error(std::string("parameter '") + name + "' must be positive");
    return v > 0 ? v : fallback;
  };
  const Vec3 diagonal = hi - lo;
  TrajectorySettings settings;
  settings.max_step = h;
  settings.initial_step = std::min(positive_or("step", 0.5 * h), h);
  settings.min_step = 1e-4 * h;
  settings.tolerance = positive_or("tolerance", 1e-3 * h);
  settings.max_length = positive_or("max_length", 2 * std::sqrt(dot(diagonal, diagonal)));
  settings.hydrostatic = param.real("hydrostatic");
  const double width = positive_or("width", 0.5 * h);

  RenderGeometry out;
  out.scalar_name = "sigma1";
  out.scalar_unit = field.unit();
  RenderMesh ribbons, centres;
  for (long long n = 0; n < count; ++n) {
    progress.check();
    progress.report(static_cast<double>(n) / count, "stress ribbons");
    const double t = count == 1 ? 0.5 : static_cast<double>(n) / (count - 1);
    append_ribbon(full_trajectory(field, start + t * (end - start), settings), width, ribbons, centres);
  }
  if (!ribbons.scalars.empty()) {
    const auto [mn, mx] = std::minmax_element(ribbons.scalars.begin(), ribbons.scalars.end());
    out.scalar_min = *mn;
    out.scalar_max = *mx;
  }
  out.triangle_meshes.push_back(std::move(ribbons));
  out.line_sets.push_back(std::move(centres));
  progress.report(1.0, "stress ribbons");
  return out;
}

}  // namespace adit::trajectory_ribbons

ADIT_PLUGIN("adit.trajectory_ribbons", "Stress trajectory ribbons", "1.0.0", "visualizer") {
  registrar.add<adit::trajectory_ribbons::RibbonVisualizer>();
}
