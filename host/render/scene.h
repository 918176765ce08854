// What a picture shows, independent of the backend: layers of render meshes
// with their draw styles, an optional colour bar and the axis labels.
// SceneRenderer uploads a scene to an engine once and draws it every frame.
#pragma once

#include "render/render_engine.h"

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::render {

enum class LayerKind { Triangles, Lines, Glyphs };

struct SceneLayer {
  std::string name;
  LayerKind kind = LayerKind::Triangles;
  RenderMesh mesh;   // Triangles, Lines
  GlyphSet glyphs;   // Glyphs
  DrawStyle style;
  bool visible = true;
};

struct Scene {
  std::vector<SceneLayer> layers;
  std::optional<ColourBar> colour_bar;
  TriadLabels triad;
  AxisFrame axes;

  SceneLayer& add_surface(const TriangleSurface& surface, const std::string& scalar_field = "");
  SceneLayer& add_polylines(const std::vector<Polyline>& polylines, const std::string& name);
  // Every mesh, line set and glyph set of a visualizer's output; sets the
  // colour bar from its scalar name, unit and range.
  void add_geometry(const RenderGeometry& geometry, const std::string& name);
  // Centre of all positions in model coordinates (double precision), the
  // origin to hand to RenderEngine::set_origin.
  Vec3 centre() const;
  bool empty() const;
};

class SceneRenderer {
 public:
  explicit SceneRenderer(RenderEngine& engine) : engine_(engine) {}
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Releases what was uploaded before, sets the engine origin to the scene
  // centre and uploads every layer.
  void upload(const Scene& scene);
  // Scene-coordinate bounds of the visible layers.
  Bounds bounds(const Scene& scene) const;
  // One whole frame: layers, colour bar, triad.
  void draw(const Scene& scene, FrameSettings frame);

 private:
  void release_all();
  RenderEngine& engine_;
  std::vector<MeshId> ids_;  // parallel to scene.layers
};

}  // namespace adit::render
