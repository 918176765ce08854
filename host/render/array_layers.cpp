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

std::optional<SensorPick> pick_sensor(const core::Document& document, const Ray& ray) {
  std::optional<SensorPick> best;
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const core::Entity& entity = document.at(id);
    for (const LabelledPoints& sensors : std::get<core::DatasetData>(entity.data).labelled_points) {
      const double radius = 0.5 * sensor_marker_size(sensors);
      for (std::size_t i = 0; i < sensors.positions.size(); ++i) {
        // Ray against the marker's sphere: the nearer crossing in front.
        const Vec3 to = sensors.positions[i] - ray.origin;
        const double along = dot(to, ray.direction);
        const double miss2 = dot(to, to) - along * along;
        if (miss2 > radius * radius) continue;
        const double t = along - std::sqrt(radius * radius - miss2);
        if (t < 0 || (best && best->distance <= t)) continue;
        SensorPick pick;
        pick.dataset = entity.name;
        pick.name = i < sensors.labels.size() ? sensors.labels[i] : std::to_string(i + 1);
        pick.sensor = i;
        pick.position = sensors.positions[i];
        pick.distance = t;
        for (const Field& f : sensors.attributes.fields)
          if (f.kind == FieldKind::Scalar && i < f.values.size()) pick.attributes.emplace_back(f.name, f.values[i]);
        best = std::move(pick);
      }
    }
  }
  return best;
}

}  // namespace adit::render
