// The 3D viewport panel: the document's scene drawn by the OpenGL render
// engine into a texture shown as an ImGui image. Mouse: left drag orbits,
// right or middle drag pans, wheel zooms; F fits; a click (press and
// release without dragging) picks the point under the mouse. The scene is
// rebuilt from the document and its visual layers when it changes.
#pragma once

#include "core/document/document.h"
#include "render/camera.h"
#include "render/document_scene.h"
#include "render/gl_engine.h"
#include "render/picking.h"
#include "render/visual_layers.h"
#include "render/scene.h"

#include <memory>

namespace adit::gui {

class Log;

class Viewport {
 public:
  Viewport();
  ~Viewport();

  void scene_changed() { scene_dirty_ = true; }
  void request_fit() { fit_pending_ = true; }
  void set_view(render::ViewPreset preset);
  void set_wireframe(bool on);
  bool wireframe() const { return options_.wireframe; }
  render::SceneOptions& options() { return options_; }

  // Draws into the current ImGui window's remaining content region.
  void draw(const core::Document& document, render::VisualLayerBuilder& layers, Log& log);
  // The last picked point and the values there (nullopt: none or missed).
  const std::optional<render::PickHit>& picked() const { return picked_; }
  const std::optional<render::PointValues>& picked_values() const { return picked_values_; }
  // Picks the point at the centre of the last drawn frame (scripted runs).
  void pick_centre(const core::Document& document);
  void clear_pick() {
    picked_.reset();
    picked_values_.reset();
  }
  // Releases GL objects while the context is still current.
  void release_gl();

 private:
  void rebuild(const core::Document& document, render::VisualLayerBuilder& layers, Log& log);
  void handle_mouse(float width, float height);
  void pick_at(const core::Document& document, float x, float y, float width, float height);

  render::SceneOptions options_;
  std::unique_ptr<render::GlEngine> engine_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::Scene scene_;
  render::Camera camera_;
  bool scene_dirty_ = true, fit_pending_ = true;
  float aspect_ = 1.5f;
  float dragged_ = 0.0f;
  float last_width_ = 0.0f, last_height_ = 0.0f;  // mouse travel since the left button went down
  std::optional<render::PickHit> picked_;
  std::optional<render::PointValues> picked_values_;
};

}  // namespace adit::gui
