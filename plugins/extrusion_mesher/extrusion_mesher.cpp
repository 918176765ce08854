#include "extrusion_mesher.h"

#include "sweep_frames.h"

#include <adit/error.h>
#include <adit/meshing/polyline_tools.h>
#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>

namespace adit::extrusion {

using namespace adit::meshing;

namespace {

// Refuse meshes this large: a typo in element_size must not eat the memory.
constexpr double kMaxTriangles = 5e6;

double signed_area_2d(const std::vector<std::pair<double, double>>& pts) {
  double area = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& [x0, y0] = pts[i];
    const auto& [x1, y1] = pts[(i + 1) % pts.size()];
    area += x0 * y1 - x1 * y0;
  }
  return area / 2;
}

// Largest ratio of a quad's sides for which both of its right triangles keep
// aspect ratio (sqrt(3) L_max^2 / 4A, 1 for equilateral) below `limit`:
// sqrt(3)(a^2 + b^2) / (2ab) <= limit. With a margin for skewed quads.
double side_ratio_limit(double limit) {
  const double k = 2 * limit / std::sqrt(3.0);  // r + 1/r <= k
  const double r = (k + std::sqrt(std::max(0.0, k * k - 4))) / 2;
  return std::max(1.0, 0.8 * r);
}

}  // namespace

std::string ExtrusionMesher::description() const {
  return "Extrudes a contour (input 1, closed or open) along its plane normal by 'distance', or "
         "along a path polyline (input 2, open). The contour is placed at each path vertex square to "
         "the averaged tangent, with its 'up' kept as close to world up (+z) as possible so a "
         "tunnel's floor stays down (rotation-minimizing where the path is near vertical). The "
         "contour's own up is world up projected onto its plane (world north +y for a contour "
         "drawn in plan); its offsets are taken from the path's first point. Contour and path are "
         "resampled to 'element_size', keeping corners sharper than 'corner_angle', and the path "
         "spacing is chosen so no triangle's aspect ratio exceeds 'max_aspect_ratio'. The ends are "
         "left open for the facer. Triangles face outward (into rock) for a closed contour.";
}

std::vector<ParamDesc> ExtrusionMesher::parameters() const {
  return {real_param("element_size", 2.0, "m", "Target edge length of the triangles.", 1e-6, 1e6),
          real_param("distance", 10.0, "m", "Extrusion distance along the contour's normal when no path is given.",
                     -1e7, 1e7),
          real_param("corner_angle", 30.0, "deg", "Contour and path vertices turning more than this are kept as corners.",
                     0.0, 180.0),
          real_param("max_aspect_ratio", 3.0, "", "Upper bound on triangle aspect ratio (1 = equilateral).", 1.5, 100.0),
          boolean_param("reverse", false, "Reverse the triangles (for open contours, whose outside is not known).")};
}

TriangleSurface ExtrusionMesher::mesh(const std::vector<Polyline>& inputs, const ParamValues& given,
                                      Progress& progress) const {
  const ParameterReader params(*this, given);
  const double h = params.real("element_size");
  const double corner = params.real("corner_angle");
  const double ratio = side_ratio_limit(params.real("max_aspect_ratio"));
  if (!(h > 0) || !std::isfinite(h)) throw Error("extrusion: element_size must be positive");
  if (inputs.empty() || inputs.size() > 2) {
    throw Error("extrusion: expects a contour and optionally a path, got " + std::to_string(inputs.size()) +
                " polylines");
  }
  const Polyline& contour_line = inputs[0];
  const std::string contour_name = "extrusion contour '" + contour_line.name + "'";
  const bool closed = contour_line.closed;
  std::vector<Vec3> contour = cleaned_points(contour_line, 0, contour_name);
  const double size = extent(contour);
  contour = cleaned_points(contour_line, 1e-9 * size, contour_name);
  if (contour.size() < (closed ? 3u : 2u) || !(size > 0)) {
    throw Error(contour_name + ": needs at least " + std::string(closed ? "3" : "2") + " distinct points");
  }
  const Vec3 contour_normal = newell_normal(contour);
  const bool has_area = closed && norm(contour_normal) > 1e-9 * size * size;
  if (closed && !has_area) throw Error(contour_name + ": encloses no area");

  std::vector<Vec3> path;
  if (inputs.size() == 2) {
    const std::string path_name = "extrusion path '" + inputs[1].name + "'";
    if (inputs[1].closed) throw Error(path_name + ": must be open (a closed path has no ends)");
    std::vector<Vec3> raw = cleaned_points(inputs[1], 0, path_name);
    path = cleaned_points(inputs[1], 1e-9 * std::max(size, extent(raw)), path_name);
    if (path.size() < 2) throw Error(path_name + ": needs at least 2 distinct points");
  } else {
    if (!has_area) throw Error(contour_name + ": an open contour needs a path (input 2)");
    const double distance = params.real("distance");
    if (!(std::abs(distance) > 0) || !std::isfinite(distance)) throw Error("extrusion: distance must be non-zero");
    Vec3 centroid;
    for (const Vec3& p : contour) centroid = centroid + (1.0 / contour.size()) * p;
    path = {centroid, centroid + distance * unit(contour_normal, contour_name)};
  }

  // The contour's own plane frame, its normal along the path's start.
  const Vec3 start_dir = unit(path[1] - path[0], "extrusion path start");
  Vec3 plane_normal = has_area ? unit(contour_normal, contour_name) : start_dir;
  if (dot(plane_normal, start_dir) < 0) plane_normal = -1.0 * plane_normal;
  for (const Vec3& p : contour) {
    if (has_area && std::abs(dot(p - contour[0], plane_normal)) > 1e-2 * size) {
      throw Error(contour_name + ": is not planar");
    }
  }
  const Frame contour_frame = plane_frame(plane_normal);

  // Contour spacing and path spacing together keep quads within `ratio`.
  std::vector<Vec3> ring;
  double path_spacing = h, contour_spacing = h;
  for (int attempt = 0;; ++attempt) {
    ring = resample(contour, closed, contour_spacing, corner);
    double shortest, longest;
    segment_range(ring, closed, shortest, longest);
    if (longest <= shortest * ratio * ratio || attempt == 8) {
      path_spacing = std::clamp(h, longest / ratio, std::max(longest / ratio, shortest * ratio));
      break;
    }
    contour_spacing *= 0.7;
  }
  std::vector<std::pair<double, double>> offsets;
  for (const Vec3& p : ring) {
    const Vec3 d = p - path[0];
    offsets.emplace_back(dot(d, contour_frame.side), dot(d, contour_frame.up));
  }
  bool flip = params.boolean("reverse");
  if (closed && signed_area_2d(offsets) < 0) flip = !flip;

  const std::vector<Vec3> stations = resample(path, false, path_spacing, corner);
  const double triangles = 2.0 * ring.size() * (stations.size() - 1);
  if (triangles > kMaxTriangles) {
    throw Error("extrusion: element_size " + std::to_string(h) + " m would make " +
                std::to_string(static_cast<long long>(triangles)) + " triangles");
  }
  const std::vector<Frame> frames = sweep_frames(stations);
  std::vector<std::vector<Vec3>> rings;
  rings.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    if (i % 64 == 0) {
      progress.check();
      progress.report(static_cast<double>(i) / stations.size(), "extruding");
    }
    std::vector<Vec3> placed;
    placed.reserve(offsets.size());
    for (const auto& [a, b] : offsets) placed.push_back(stations[i] + place(frames[i], a, b));
    rings.push_back(std::move(placed));
  }
  TriangleSurface surface = tile_rings(rings, closed, flip);
  surface.name = contour_line.name;
  surface.layer = contour_line.layer;
  return surface;
}

}  // namespace adit::extrusion
