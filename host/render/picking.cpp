#include "render/picking.h"

#include <cmath>
#include <limits>

namespace adit::render {
namespace {

Vec3 to_vec3(glm::vec3 v) {
  return {v.x, v.y, v.z};
}
Vec3 cross3(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Möller-Trumbore in double precision: distance t and barycentric (u, v).
bool intersect(const Ray& ray, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross3(ray.direction, e2);
  const double det = dot(e1, p);
  if (std::fabs(det) < 1e-300) return false;
  const Vec3 s = ray.origin - a;
  u = dot(s, p) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = cross3(s, e1);
  v = dot(ray.direction, q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  t = dot(e2, q) / det;
  return t > 0.0;
}

const char* const kTensorParts[6] = {"xx", "yy", "zz", "xy", "yz", "zx"};
const char* const kVectorParts[3] = {"x", "y", "z"};

}  // namespace

Ray pick_ray(const Camera& camera, Vec3 scene_origin, float ndc_x, float ndc_y, float aspect) {
  if (camera.orthographic()) {
    // Parallel rays from the pixel's place on a plane far behind the eye:
    // the view shows what lies behind the eye too.
    const float h = camera.half_height();
    const glm::vec3 offset = camera.right() * (ndc_x * h * aspect) + camera.up() * (ndc_y * h);
    const Vec3 start =
        to_vec3(camera.eye() + offset - camera.forward() * (100.0f * camera.distance()));
    return {scene_origin + start, to_vec3(camera.forward())};
  }
  const float h = std::tan(0.5f * camera.vertical_fov());
  const glm::vec3 d =
      camera.forward() + camera.right() * (ndc_x * h * aspect) + camera.up() * (ndc_y * h);
  Vec3 direction = to_vec3(d);
  direction = (1.0 / norm(direction)) * direction;
  return {scene_origin + to_vec3(camera.eye()), direction};
}

std::size_t opaque_triangle_count(const Scene& scene) {
  std::size_t count = 0;
  for (const SceneLayer& layer : scene.layers)
    if (layer.visible && layer.kind == LayerKind::Triangles && layer.style.opacity >= 1.0f)
      count += layer.mesh.indices.size() / 3;
  return count;
}

bool point_hidden(const Scene& scene, Vec3 eye, Vec3 point, double tolerance) {
  const Vec3 to = point - eye;
  const double length = norm(to);
  if (!(length > tolerance)) return false;
  const Ray ray{eye, (1.0 / length) * to};
  for (const SceneLayer& layer : scene.layers) {
    if (!layer.visible || layer.kind != LayerKind::Triangles || layer.style.opacity < 1.0f)
      continue;
    const RenderMesh& mesh = layer.mesh;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const std::uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
      if (ia >= mesh.positions.size() || ib >= mesh.positions.size() || ic >= mesh.positions.size())
        continue;
      double t = 0, u = 0, v = 0;
      if (intersect(ray, mesh.positions[ia], mesh.positions[ib], mesh.positions[ic], t, u, v) &&
          t < length - tolerance)
        return true;
    }
  }
  return false;
}

std::optional<PickHit> pick(const Scene& scene, const Ray& ray) {
  std::optional<PickHit> best;
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    const SceneLayer& layer = scene.layers[l];
    if (!layer.visible || layer.kind != LayerKind::Triangles) continue;
    const RenderMesh& mesh = layer.mesh;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const std::uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
      if (ia >= mesh.positions.size() || ib >= mesh.positions.size() || ic >= mesh.positions.size())
        continue;
      double t = 0, u = 0, v = 0;
      if (!intersect(ray, mesh.positions[ia], mesh.positions[ib], mesh.positions[ic], t, u, v))
        continue;
      if (best && t >= best->distance) continue;
      PickHit hit;
      hit.position = ray.origin + t * ray.direction;
      hit.layer = l;
      hit.distance = t;
      if (layer.style.use_scalars && mesh.scalars.size() == mesh.positions.size()) {
        hit.scalar =
            float((1.0 - u - v) * mesh.scalars[ia] + u * mesh.scalars[ib] + v * mesh.scalars[ic]);
        hit.scalar_name = layer.field;
      }
      best = hit;
    }
  }
  return best;
}

std::optional<PointValues> values_near(const core::Document& document, Vec3 position) {
  const TriangleSurface* nearest = nullptr;
  std::size_t vertex = 0;
  double best = std::numeric_limits<double>::infinity();
  for (core::EntityId id : document.ids(core::EntityKind::Dataset)) {
    const auto& data = std::get<core::DatasetData>(document.at(id).data);
    for (const TriangleSurface& surface : data.surfaces)
      for (std::size_t v = 0; v < surface.vertices.size(); ++v) {
        const Vec3 d = surface.vertices[v] - position;
        const double distance = dot(d, d);
        if (distance < best) {
          best = distance;
          nearest = &surface;
          vertex = v;
        }
      }
  }
  if (!nearest) return std::nullopt;
  PointValues values;
  values.surface = nearest->name;
  values.vertex = vertex;
  values.vertex_position = nearest->vertices[vertex];
  values.distance = std::sqrt(best);
  for (const Field& f : nearest->point_fields.fields) {
    if (f.size() != nearest->vertices.size()) continue;
    const std::size_t n = f.values.size() / nearest->vertices.size();
    if (n == 1) values.values.emplace_back(f.name, f.values[vertex]);
    if (n == 3)
      for (int c = 0; c < 3; ++c)
        values.values.emplace_back(f.name + "." + kVectorParts[c], f.values[3 * vertex + c]);
    if (n == 6)
      for (int c = 0; c < 6; ++c)
        values.values.emplace_back(f.name + "." + kTensorParts[c], f.values[6 * vertex + c]);
  }
  return values;
}

}  // namespace adit::render
