// The 3D viewport panel: the document's scene drawn by the OpenGL render
// engine into a texture shown as an ImGui image. Mouse: left drag orbits,
// right or middle drag pans, wheel zooms; F fits; a click (press and
// release without dragging) picks the point under the mouse. The scene is
// rebuilt from the document and its visual layers when it changes.
#pragma once

#include "core/document/document.h"
#include "gui/motion_quality.h"
#include "render/camera.h"
#include "render/document_scene.h"
#include "render/gl_engine.h"
#include "render/array_layers.h"
#include "render/picking.h"
#include "render/visual_layers.h"
#include "render/scene.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace adit::gui {

class Log;

// A picture to write: where, and its size (0: the viewport's).
struct PictureRequest {
  std::string path;
  int width = 0, height = 0;
};

class Viewport {
 public:
  Viewport();
  ~Viewport();

  void scene_changed() { scene_dirty_ = true; }
  void request_fit() { fit_pending_ = true; }
  void set_view(render::ViewPreset preset);
  // Orthographic, straight along `direction` (scene = model directions), then fits.
  void look_along(glm::vec3 direction);
  void set_projection(render::Projection projection) { camera_.set_projection(projection); }
  // A scale bar in metres, drawn in orthographic views (live and in pictures).
  void set_scale_bar(bool on) {
    scale_bar_ = on;
    motion_.invalidate();
  }
  bool scale_bar() const { return scale_bar_; }
  // A title at the top left of saved pictures ("" for none).
  void set_picture_title(std::string title) { picture_title_ = std::move(title); }
  // Turns the camera about its target (radians), as a left drag does.
  void orbit(float yaw, float pitch) {
    camera_.orbit(yaw, pitch);
    framed_.reset();
  }
  // factor > 1 moves closer, as the wheel does.
  void zoom(float factor) {
    camera_.zoom(factor);
    framed_.reset();
  }
  void set_wireframe(bool on);
  // Multisampled frames while the view moves too (by default only on a GPU:
  // a software renderer draws moving frames at one sample).
  void set_smooth_while_moving(bool on) { motion_.set_smooth_while_moving(on); }
  bool smooth_while_moving() const { return motion_.smooth_while_moving(); }
  // The last frame was a moving one at reduced quality: the window should
  // draw the next frame without waiting for input.
  bool refine_pending() const { return motion_.refine_pending(); }
  bool wireframe() const { return options_.wireframe; }
  render::SceneOptions& options() { return options_; }
  // Colour by quality (nullopt: off); visual layers are left out meanwhile.
  void set_quality(std::optional<render::QualityMeasure> measure);
  std::optional<render::QualityMeasure> quality() const { return options_.quality; }
  // Layers drawn over the document's scene (the mesh-check highlights).
  void set_extra_layers(std::vector<render::SceneLayer> layers);
  // X-ray: while there are extra layers, the document's own layers are drawn
  // half transparent so highlights behind a surface still show.
  void set_xray(bool on);
  bool xray() const { return xray_; }
  // Frames a sphere given in model coordinates: the camera targets its
  // centre, keeps its direction and backs off until the sphere fits.
  void focus(Vec3 centre, double radius);
  // The camera's target in model coordinates.
  Vec3 target() const;
  float camera_distance() const { return camera_.distance(); }
  // A modelling tool drawing over the picture (viewport_overlay.cpp): called
  // at the end of each draw, the viewport's button being the last ImGui
  // item. While the left button is captured, left drags do not orbit and
  // clicks do not pick.
  void set_overlay(std::function<void(Viewport&)> overlay) { overlay_ = std::move(overlay); }
  void capture_left_button(bool captured) { left_captured_ = captured; }
  const render::Camera& camera() const { return camera_; }
  // The scene last drawn (model coordinates), for the overlay's occlusion.
  const render::Scene& scene() const { return scene_; }
  Vec3 scene_origin() const { return engine_ ? engine_->origin() : Vec3{}; }
  // The last frame's picture in ImGui screen coordinates: x, y, width, height.
  std::array<float, 4> image_rect() const { return {image_x_, image_y_, last_width_, last_height_}; }

  // Draws into the current ImGui window's remaining content region.
  void draw(const core::Document& document, render::VisualLayerBuilder& layers, Log& log);
  // The last picked point and the values there (nullopt: none or missed).
  const std::optional<render::PickHit>& picked() const { return picked_; }
  const std::optional<render::PointValues>& picked_values() const { return picked_values_; }
  // The event sphere last picked when nearer than any surface there.
  const std::optional<render::EventPick>& picked_event() const { return picked_event_; }
  // The sensor marker last picked when nearer than any surface or event there.
  const std::optional<render::SensorPick>& picked_sensor() const { return picked_sensor_; }
  // What a click along `ray` picks (a click casts its ray from the camera,
  // a script's `pick` one of its own): only the nearest of a surface point,
  // an event sphere and a sensor marker stays picked.
  void pick_along(const core::Document& document, const render::Ray& ray);
  // View > Save picture: at the next draw, the view is drawn once more at
  // width x height (0: the viewport's size) with full multisampling, colour
  // bar and triad, and written to `path` as PNG (atomically); the result
  // goes to the log.
  void request_picture(const std::string& path, int width = 0, int height = 0);
  bool picture_pending() const { return picture_.has_value(); }
  // Picks the point at the centre of the last drawn frame (scripted runs).
  void pick_centre(const core::Document& document);
  void clear_pick() {
    picked_.reset();
    picked_values_.reset();
    picked_event_.reset();
    picked_sensor_.reset();
  }
  // Releases GL objects while the context is still current.
  void release_gl();

 private:
  void rebuild(const core::Document& document, render::VisualLayerBuilder& layers, Log& log);
  void write_picture(Log& log);
  void handle_mouse(float width, float height);
  void pick_at(const core::Document& document, float x, float y, float width, float height);

  render::SceneOptions options_;
  std::unique_ptr<render::GlEngine> engine_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::Scene scene_;
  render::Camera camera_;
  bool scene_dirty_ = true, fit_pending_ = true;
  // What the camera was last fitted to, until the user moves it: a picture
  // of another shape fits the same box to its own shape, so it does not
  // depend on the viewport's size when the fit ran (in the first frames,
  // before the window's layout settles, it is another size).
  std::optional<render::Bounds> framed_;
  float aspect_ = 1.5f;
  float dragged_ = 0.0f;
  float last_width_ = 0.0f, last_height_ = 0.0f;  // mouse travel since the left button went down
  std::optional<render::PickHit> picked_;
  std::optional<render::PointValues> picked_values_;
  std::optional<render::EventPick> picked_event_;
  std::optional<render::SensorPick> picked_sensor_;
  std::vector<render::SceneLayer> extra_layers_;
  bool xray_ = true;
  struct Focus {
    Vec3 centre;
    double radius;
  };
  void apply_focus();
  std::optional<Focus> focus_;  // applied again once the scene origin is known
  std::function<void(Viewport&)> overlay_;
  bool left_captured_ = false;
  float image_x_ = 0.0f, image_y_ = 0.0f;
  MotionQuality motion_{4, 1};
  std::optional<PictureRequest> picture_;
  bool scale_bar_ = false;
  std::string picture_title_;
};

}  // namespace adit::gui
