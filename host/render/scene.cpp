#include "render/scene.h"

#include "render/surface_mesh.h"

#include "core/geometry/point_box.h"

namespace adit::render {

SceneLayer& Scene::add_surface(const TriangleSurface& surface, const std::string& scalar_field) {
  SceneLayer layer;
  layer.name = surface.name;
  layer.kind = LayerKind::Triangles;
  layer.mesh = surface_render_mesh(surface, scalar_field);
  layer.style.use_scalars = !scalar_field.empty();
  layers.push_back(std::move(layer));
  return layers.back();
}

SceneLayer& Scene::add_polylines(const std::vector<Polyline>& polylines, const std::string& name) {
  SceneLayer layer;
  layer.name = name;
  layer.kind = LayerKind::Lines;
  layer.mesh = polyline_render_mesh(polylines);
  layer.style.use_scalars = false;
  layer.style.colour = {0.95f, 0.78f, 0.25f};
  layer.style.line_width = 2.0f;
  layers.push_back(std::move(layer));
  return layers.back();
}

void Scene::add_geometry(const RenderGeometry& geometry, const std::string& name) {
  ScalarMapping mapping;
  mapping.min = geometry.scalar_min;
  mapping.max = geometry.scalar_max > geometry.scalar_min ? geometry.scalar_max
                                                          : geometry.scalar_min + 1.0f;
  auto styled = [&](SceneLayer layer, bool has_scalars, float opacity) {
    layer.style.use_scalars = has_scalars;
    layer.style.scalars = mapping;
    layer.style.opacity = opacity;
    layers.push_back(std::move(layer));
  };
  for (const RenderMesh& m : geometry.triangle_meshes)
    styled({name, LayerKind::Triangles, m, {}, {}, true}, !m.scalars.empty(), m.opacity);
  for (const RenderMesh& m : geometry.line_sets)
    styled({name, LayerKind::Lines, m, {}, {}, true}, !m.scalars.empty(), m.opacity);
  for (const GlyphSet& g : geometry.glyph_sets)
    styled({name, LayerKind::Glyphs, {}, g, {}, true}, true, g.shape.opacity);
  if (!geometry.scalar_name.empty())
    colour_bar = ColourBar{mapping, geometry.scalar_name, geometry.scalar_unit};
}

Vec3 Scene::centre() const {
  // Box centre in double precision: safe at mine coordinates (1e6 m).
  core::PointBox box;
  for (const SceneLayer& layer : layers) {
    for (Vec3 p : layer.mesh.positions) box.add(p);
    for (const GlyphInstance& g : layer.glyphs.instances) box.add(g.origin);
  }
  return box.centre();
}

bool Scene::empty() const {
  for (const SceneLayer& layer : layers)
    if (!layer.mesh.indices.empty() || !layer.glyphs.instances.empty()) return false;
  return true;
}

SceneRenderer::~SceneRenderer() { release_all(); }

void SceneRenderer::release_all() {
  for (MeshId id : ids_)
    if (id) engine_.release(id);
  ids_.clear();
}

void SceneRenderer::upload(const Scene& scene) {
  release_all();
  engine_.set_origin(scene.centre());
  for (const SceneLayer& layer : scene.layers) {
    switch (layer.kind) {
      case LayerKind::Triangles: ids_.push_back(engine_.upload_triangles(layer.mesh)); break;
      case LayerKind::Lines: ids_.push_back(engine_.upload_lines(layer.mesh)); break;
      case LayerKind::Glyphs: ids_.push_back(engine_.upload_glyphs(layer.glyphs)); break;
    }
  }
}

Bounds SceneRenderer::bounds(const Scene& scene) const {
  Bounds b;
  for (std::size_t i = 0; i < ids_.size() && i < scene.layers.size(); ++i)
    if (ids_[i] && scene.layers[i].visible) b.add(engine_.bounds(ids_[i]));
  return b;
}

void SceneRenderer::draw(const Scene& scene, FrameSettings frame) {
  frame.scene_bounds = bounds(scene);
  engine_.begin_frame(frame);
  for (std::size_t i = 0; i < ids_.size() && i < scene.layers.size(); ++i)
    if (ids_[i] && scene.layers[i].visible) engine_.draw(ids_[i], scene.layers[i].style);
  if (scene.colour_bar) engine_.draw_colour_bar(*scene.colour_bar);
  engine_.draw_axis_triad(scene.triad);
  engine_.end_frame();
}

}  // namespace adit::render
