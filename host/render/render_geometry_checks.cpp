#include "render/render_geometry_checks.h"

#include <cmath>

namespace adit::render {
namespace {

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::string check_mesh(const RenderMesh& mesh, int indices_per_primitive, const std::string& what) {
  const std::size_t n = mesh.positions.size();
  if (mesh.indices.size() % indices_per_primitive != 0)
    return what + ": " + std::to_string(mesh.indices.size()) + " indices is not a multiple of " +
           std::to_string(indices_per_primitive);
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    return what + ": " + std::to_string(mesh.normals.size()) + " normals for " +
           std::to_string(n) + " vertices";
  if (!mesh.scalars.empty() && mesh.scalars.size() != n)
    return what + ": " + std::to_string(mesh.scalars.size()) + " scalars for " +
           std::to_string(n) + " vertices";
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= n)
      return what + ": index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
             " but there are " + std::to_string(n) + " vertices";
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(mesh.positions[i])) return what + ": vertex " + std::to_string(i) + " is not finite";
  return {};
}

std::string check_glyphs(const GlyphSet& glyphs) {
  std::string shape = check_mesh(glyphs.shape, 3, "glyph shape");
  if (!shape.empty()) return shape;
  for (std::size_t i = 0; i < glyphs.instances.size(); ++i) {
    const GlyphInstance& g = glyphs.instances[i];
    if (!finite(g.origin) || !finite(g.axes[0]) || !finite(g.axes[1]) || !finite(g.axes[2]))
      return "glyph " + std::to_string(i) + " is not finite";
  }
  return {};
}

Bounds mesh_bounds(const RenderMesh& mesh, const std::function<glm::vec3(Vec3)>& to_scene) {
  Bounds b;
  for (Vec3 p : mesh.positions) b.add(to_scene(p));
  return b;
}

Bounds glyph_bounds(const GlyphSet& glyphs, const std::function<glm::vec3(Vec3)>& to_scene) {
  Bounds b;
  for (const GlyphInstance& g : glyphs.instances)
    for (Vec3 p : glyphs.shape.positions)
      b.add(to_scene(g.origin + p.x * g.axes[0] + p.y * g.axes[1] + p.z * g.axes[2]));
  return b;
}

}  // namespace adit::render
