// What a picture shows, independent of the backend: layers of render meshes
// with their draw styles, a colour bar per field shown and the axis labels.
// SceneRenderer uploads a scene to an engine once and draws it every frame.
#pragma once

#include "render/render_engine.h"

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::render {

enum class LayerKind { Triangles, Lines, Glyphs, Spheres };

struct SceneLayer {
  std::string name;
  LayerKind kind = LayerKind::Triangles;
  RenderMesh mesh;   // Triangles, Lines
  GlyphSet glyphs;   // Glyphs
  SphereSet spheres;  // Spheres
  DrawStyle style;
  bool visible = true;
  // What the scalars of a scalar-coloured layer are ("sigma1", "MPa"):
  // every layer of one field is coloured by one mapping, its colour bar's.
  std::string field, unit;
  // > 0: the visualizer contoured the layer in this many intervals over its
  // range (each triangle within one, the scalars the true values), so the
  // field's bar uses them.
  int fixed_bands = 0;
  // The range of the values themselves, before any sharing or rounding of
  // the mapping (min > max: not known, the mapping's range stands in).
  float value_min = 1.0f, value_max = 0.0f;
};

struct Scene {
  std::vector<SceneLayer> layers;
  // One bar per field shown, in the order the fields first appear; each
  // scalar-coloured layer uses exactly its field's bar mapping
  // (share_colour_bars in colour_bars.h makes it so).
  std::vector<ColourBar> colour_bars;
  TriadLabels triad;
  AxisFrame axes;

  SceneLayer& add_surface(const TriangleSurface& surface, const std::string& scalar_field = "");
  SceneLayer& add_polylines(const std::vector<Polyline>& polylines, const std::string& name);
  // Every mesh, line set and glyph set of a visualizer's output, labelled
  // with its scalar name and unit and mapped over its range; `bands` > 0
  // when the visualizer drew that many discrete bands.
  void add_geometry(const RenderGeometry& geometry, const std::string& name, int bands = 0);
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
