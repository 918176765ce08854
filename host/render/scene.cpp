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
  layer.field = scalar_field;
  if (const Field* field = surface.point_fields.find(scalar_field)) layer.unit = field->unit;
  else if (const Field* cells = surface.cell_fields.find(scalar_field)) layer.unit = cells->unit;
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

void Scene::add_geometry(const RenderGeometry& geometry, const std::string& name, int bands) {
  ScalarMapping mapping;
  mapping.min = geometry.scalar_min;
  mapping.max = geometry.scalar_max > geometry.scalar_min ? geometry.scalar_max
                                                          : geometry.scalar_min + 1.0f;
  mapping.bands = bands;
  auto layer_of = [&](LayerKind kind) {
    SceneLayer layer;
    layer.name = name;
    layer.kind = kind;
    return layer;
  };
  auto styled = [&](SceneLayer layer, bool has_scalars, float opacity) {
    layer.style.use_scalars = has_scalars;
    layer.style.scalars = mapping;
    layer.style.opacity = opacity;
    if (has_scalars) {
      layer.field = geometry.scalar_name;
      layer.unit = geometry.scalar_unit;
      layer.fixed_bands = bands;
      layer.value_min = geometry.scalar_min;
      layer.value_max = geometry.scalar_max;
    }
    layers.push_back(std::move(layer));
  };
  for (const RenderMesh& m : geometry.triangle_meshes) {
    SceneLayer layer = layer_of(LayerKind::Triangles);
    layer.mesh = m;
    styled(std::move(layer), !m.scalars.empty(), m.opacity);
  }
  for (const RenderMesh& m : geometry.line_sets) {
    SceneLayer layer = layer_of(LayerKind::Lines);
    layer.mesh = m;
    styled(std::move(layer), !m.scalars.empty(), m.opacity);
  }
  for (const GlyphSet& g : geometry.glyph_sets) {
    SceneLayer layer = layer_of(LayerKind::Glyphs);
    layer.glyphs = g;
    styled(std::move(layer), true, g.shape.opacity);
  }
}

Vec3 Scene::centre() const {
  // Box centre in double precision: safe at mine coordinates (1e6 m).
  core::PointBox box;
  for (const SceneLayer& layer : layers) {
    for (Vec3 p : layer.mesh.positions) box.add(p);
    for (const GlyphInstance& g : layer.glyphs.instances) box.add(g.origin);
    for (Vec3 c : layer.spheres.centres) box.add(c);
  }
  return box.centre();
}

bool Scene::empty() const {
  for (const SceneLayer& layer : layers)
    if (!layer.mesh.indices.empty() || !layer.glyphs.instances.empty() || !layer.spheres.centres.empty())
      return false;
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
      case LayerKind::Spheres: ids_.push_back(engine_.upload_spheres(layer.spheres)); break;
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
  for (const ColourBar& bar : scene.colour_bars) engine_.draw_colour_bar(bar);
  engine_.draw_axis_triad(scene.triad);
  engine_.end_frame();
}

}  // namespace adit::render
