#include "render/array_layers.h"

#include "render/surface_mesh.h"

#include <algorithm>
#include <cmath>

namespace adit::render {
namespace {

// A unit octahedron (vertices at distance 0.5), outward normals.
TriangleSurface octahedron() {
  TriangleSurface s;
  s.vertices = {{0.5, 0, 0}, {-0.5, 0, 0}, {0, 0.5, 0}, {0, -0.5, 0}, {0, 0, 0.5}, {0, 0, -0.5}};
  s.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return s;
}

}  // namespace

double sensor_marker_size(const LabelledPoints& sensors) {
  if (sensors.positions.empty()) return 1.0;
  Vec3 lo = sensors.positions.front(), hi = lo;
  for (Vec3 p : sensors.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return std::max(1.0, distance(lo, hi) / 40.0);
}

SceneLayer sensor_markers(const LabelledPoints& sensors, const std::string& name) {
  SceneLayer layer;
  layer.name = name;
  layer.kind = LayerKind::Glyphs;
  layer.glyphs.shape = surface_render_mesh(octahedron());
  const double size = sensor_marker_size(sensors);
  for (Vec3 p : sensors.positions)
    layer.glyphs.instances.push_back({p, {Vec3{size, 0, 0}, Vec3{0, size, 0}, Vec3{0, 0, size}}, 0.0f});
  layer.style.use_scalars = false;
  layer.style.colour = {0.2f, 0.85f, 0.3f};
  return layer;
}

SceneLayer ray_lines(const SegmentSet& rays, const std::string& name) {
  SceneLayer layer;
  layer.name = name;
  layer.kind = LayerKind::Lines;
  const std::size_t n = std::min(rays.starts.size(), rays.ends.size());
  layer.mesh.positions.reserve(2 * n);
  for (std::size_t s = 0; s < n; ++s) {
    layer.mesh.indices.push_back(static_cast<std::uint32_t>(layer.mesh.positions.size()));
    layer.mesh.positions.push_back(rays.starts[s]);
    layer.mesh.indices.push_back(static_cast<std::uint32_t>(layer.mesh.positions.size()));
    layer.mesh.positions.push_back(rays.ends[s]);
  }
  layer.style.use_scalars = false;
  layer.style.colour = {0.55f, 0.85f, 0.95f};
  layer.style.line_width = 1.0f;
  layer.style.lit = false;
  return layer;
}

}  // namespace adit::render
