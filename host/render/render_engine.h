// The render-engine interface: everything the viewport draws goes through
// it, so the OpenGL backend can be swapped for the mock backend in tests.
//
//   engine.set_origin(centre_of_model);          // before uploads
//   MeshId m = engine.upload_triangles(mesh);     // once
//   engine.begin_frame(frame);                    // every frame
//   engine.draw(m, style);
//   engine.draw_colour_bar(bar);
//   engine.draw_axis_triad(labels);
//   engine.end_frame();                           // opaque, then transparent (order-independent)
//   Image picture = engine.read_pixels();
#pragma once

#include "render/bounds.h"
#include "render/camera.h"
#include "render/colour_map.h"
#include "render/image.h"
#include "render/sphere_set.h"

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace adit::render {

struct MeshId {
  std::uint32_t value = 0;  // 0: none
  explicit operator bool() const { return value != 0; }
};
inline bool operator==(MeshId a, MeshId b) { return a.value == b.value; }

// How scalars become colours. bands == 0: smooth; otherwise that many
// discrete intervals between min and max (values outside are clamped).
struct ScalarMapping {
  ColourMapId map = ColourMapId::Viridis;
  float min = 0.0f, max = 1.0f;
  int bands = 0;
};

struct DrawStyle {
  glm::vec3 colour{0.75f, 0.76f, 0.78f};  // when scalars are absent or unused
  bool use_scalars = true;
  ScalarMapping scalars;
  float opacity = 1.0f;  // < 1: after all opaque objects, blended order-independently
  bool lit = true;
  bool wireframe = false;  // triangle edges over the fill
  glm::vec3 wire_colour{0.1f, 0.1f, 0.12f};
  float line_width = 1.5f;  // for lines and wireframe, in pixels
};

// Discrete contour range bar drawn at the right edge of the picture.
struct ColourBar {
  ScalarMapping mapping;  // bands = number of intervals (0 draws 8 smooth steps)
  std::string title;      // "sigma1"
  std::string unit;       // "MPa"
  // An hsv_confidence layer's legend (confidence_legend.h): a hue per
  // interval up, saturation by `confidence` (its field's name) across.
  bool hue_confidence = false;
  std::string confidence = "";
};

// The triad's labels for east, north and up.
struct TriadLabels {
  std::string east = "E", north = "N", up = "Up";
};

struct FrameSettings {
  int width = 800, height = 600;  // pixels
  Camera camera;
  Bounds scene_bounds;  // for near and far planes
  glm::vec3 background_top{0.33f, 0.37f, 0.44f};
  glm::vec3 background_bottom{0.08f, 0.09f, 0.11f};
  std::string title;       // drawn at the top left when not empty
  bool scale_bar = false;  // drawn in orthographic views only (a length reads the same at every depth)
};

class RenderEngine {
 public:
  virtual ~RenderEngine() = default;
  virtual std::string backend_name() const = 0;

  // Positions are model coordinates; the engine subtracts the origin in
  // double precision before converting to float.
  void set_origin(Vec3 origin) { origin_ = origin; }
  Vec3 origin() const { return origin_; }
  glm::vec3 to_scene(Vec3 p) const {
    return {float(p.x - origin_.x), float(p.y - origin_.y), float(p.z - origin_.z)};
  }

  // Triangles: 3 indices each. Meshes without normals are shaded flat.
  virtual MeshId upload_triangles(const RenderMesh& mesh) = 0;
  // Line segments: 2 indices each.
  virtual MeshId upload_lines(const RenderMesh& mesh) = 0;
  virtual MeshId upload_glyphs(const GlyphSet& glyphs) = 0;
  // Impostor spheres (see sphere_set.h); lit, and coloured by their scalars
  // like a mesh.
  virtual MeshId upload_spheres(const SphereSet& spheres) = 0;
  virtual void release(MeshId mesh) = 0;
  // Scene-coordinate bounds of an uploaded mesh.
  virtual Bounds bounds(MeshId mesh) const = 0;

  virtual void begin_frame(const FrameSettings& frame) = 0;
  virtual void draw(MeshId mesh, const DrawStyle& style) = 0;
  virtual void draw_colour_bar(const ColourBar& bar) = 0;
  virtual void draw_axis_triad(const TriadLabels& labels) = 0;
  virtual void end_frame() = 0;
  // The last finished frame.
  virtual Image read_pixels() = 0;

 protected:
  // Bad calls (unknown mesh, index out of range): the mock throws; the
  // OpenGL backend collects them for the log instead of stopping a frame.
  virtual void fail(const std::string& message) = 0;

 private:
  Vec3 origin_;
};

}  // namespace adit::render
