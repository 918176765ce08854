#include "gui/viewport.h"

#include "gui/log.h"
#include "gui/opaque_image.h"
#include "render/image.h"

#include <adit/error.h>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace adit::gui {

Viewport::Viewport() = default;
Viewport::~Viewport() = default;

void Viewport::release_gl() {
  renderer_.reset();
  engine_.reset();
}

void Viewport::set_view(render::ViewPreset preset) {
  camera_.set_view(preset);
  fit_pending_ = true;
}

void Viewport::look_along(glm::vec3 direction) {
  camera_.look_along(direction);
  fit_pending_ = true;
}

void Viewport::set_wireframe(bool on) {
  options_.wireframe = on;
  scene_dirty_ = true;
}

void Viewport::set_quality(std::optional<render::QualityMeasure> measure) {
  options_.quality = measure;
  scene_dirty_ = true;
}

void Viewport::set_extra_layers(std::vector<render::SceneLayer> layers) {
  extra_layers_ = std::move(layers);
  scene_dirty_ = true;
}

void Viewport::set_xray(bool on) {
  xray_ = on;
  scene_dirty_ = true;
}

Vec3 Viewport::target() const {
  const glm::vec3 t = camera_.target();
  const Vec3 origin = engine_ ? engine_->origin() : Vec3{};
  return origin + Vec3{t.x, t.y, t.z};
}

void Viewport::focus(Vec3 centre, double radius) {
  focus_ = Focus{centre, radius};
  fit_pending_ = false;
  apply_focus();
}

void Viewport::apply_focus() {
  if (!focus_) return;
  const Vec3 origin = engine_ ? engine_->origin() : Vec3{};
  const Vec3 c = focus_->centre - origin;
  const float r = float(std::max(focus_->radius, 1e-9));
  render::Bounds box;
  box.add(glm::vec3(float(c.x) - r, float(c.y) - r, float(c.z) - r));
  box.add(glm::vec3(float(c.x) + r, float(c.y) + r, float(c.z) + r));
  camera_.fit(box, aspect_);
  framed_ = box;
}

void Viewport::rebuild(const core::Document& document, render::VisualLayerBuilder& layers, Log& log) {
  try {
    std::vector<std::string> errors;
    // Quality colours the meshes themselves: no visual layers over them.
    scene_ = options_.quality ? render::scene_from_document(document, options_)
                              : render::scene_with_layers(document, layers, options_, errors);
    for (const std::string& e : errors) log.error(e);
  } catch (const std::exception& e) {
    log.error(std::string("cannot show the document: ") + e.what());
    scene_ = {};
  }
  if (xray_ && !extra_layers_.empty())
    for (render::SceneLayer& layer : scene_.layers) layer.style.opacity = std::min(layer.style.opacity, 0.4f);
  for (const render::SceneLayer& layer : extra_layers_) scene_.layers.push_back(layer);
  const render::AxisFrame& old_axes = camera_.axes();
  const render::AxisFrame& new_axes = scene_.axes;
  if (old_axes.east != new_axes.east || old_axes.north != new_axes.north || old_axes.up != new_axes.up)
    camera_.set_axes(new_axes);
  renderer_->upload(scene_);
  for (const std::string& e : engine_->take_errors()) log.error(e);
  scene_dirty_ = false;
}

void Viewport::handle_mouse(float width, float height) {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered()) {
    if (io.MouseWheel != 0.0f) zoom(std::pow(1.15f, io.MouseWheel));
    if (ImGui::IsKeyPressed('F', false) && !io.WantTextInput) fit_pending_ = true;
  }
  if (ImGui::IsItemActivated()) dragged_ = 0.0f;
  if (ImGui::IsItemActive()) {
    const ImVec2 d = io.MouseDelta;
    dragged_ += std::fabs(d.x) + std::fabs(d.y);
    if (d.x == 0.0f && d.y == 0.0f) {
      // no motion: the framing stays
    } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && !left_captured_) {
      orbit(d.x * 0.008f, d.y * 0.008f);
    } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      camera_.pan(d.x / std::max(height, 1.0f), -d.y / std::max(height, 1.0f));
      framed_.reset();
    }
  }
  (void)width;
}

void Viewport::pick_at(const core::Document& document, float x, float y, float width, float height) {
  const float ndc_x = 2.0f * x / width - 1.0f, ndc_y = 1.0f - 2.0f * y / height;
  pick_along(document, render::pick_ray(camera_, engine_->origin(), ndc_x, ndc_y, width / height));
}

void Viewport::pick_along(const core::Document& document, const render::Ray& ray) {
  picked_ = render::pick(scene_, ray);
  picked_values_.reset();
  picked_event_ = render::pick_event(document, options_.events, ray);
  picked_sensor_ = render::pick_sensor(document, ray);
  // A marker or sphere in front of (or on) the surface hides it.
  double nearest = picked_ ? picked_->distance : std::numeric_limits<double>::infinity();
  if (picked_event_ && picked_event_->distance <= nearest) {
    nearest = picked_event_->distance;
    picked_.reset();
  } else {
    picked_event_.reset();
  }
  if (picked_sensor_ && picked_sensor_->distance <= nearest) {
    picked_.reset();
    picked_event_.reset();
  } else {
    picked_sensor_.reset();
  }
  if (picked_) picked_values_ = render::values_near(document, picked_->position);
}

void Viewport::request_picture(const std::string& path, int width, int height) {
  picture_ = PictureRequest{path, std::max(width, 0), std::max(height, 0)};
}

void Viewport::write_picture(Log& log) {
  const PictureRequest request = *picture_;
  picture_.reset();
  render::FrameSettings frame;
  frame.width = request.width > 0 ? request.width : int(last_width_);
  frame.height = request.height > 0 ? request.height : int(last_height_);
  frame.camera = camera_;
  if (framed_ && request.width > 0 && request.height > 0)
    frame.camera.fit(*framed_, float(request.width) / float(request.height));
  frame.scale_bar = scale_bar_;
  frame.title = picture_title_;
  try {
    if (frame.width < 16 || frame.height < 16 || frame.width > 16384 || frame.height > 16384)
      throw Error("picture size " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                  " is not between 16 and 16384 pixels a side");
    engine_->set_samples(4);
    renderer_->draw(scene_, frame);
    render::write_png(engine_->read_pixels(), request.path);
    log.info("wrote picture " + request.path + " (" + std::to_string(frame.width) + "x" +
             std::to_string(frame.height) + ")");
  } catch (const std::exception& e) {
    log.error("save picture: " + std::string(e.what()));
  }
  for (const std::string& e : engine_->take_errors()) log.error(e);
  motion_.invalidate();  // the engine's picture is now this one: draw the view again
}

void Viewport::pick_centre(const core::Document& document) {
  if (!engine_ || last_width_ <= 0.0f) return;
  pick_at(document, 0.5f * last_width_, 0.5f * last_height_, last_width_, last_height_);
}

void Viewport::draw(const core::Document& document, render::VisualLayerBuilder& layers, Log& log) {
  if (!engine_) {
    engine_ = std::make_unique<render::GlEngine>();
    renderer_ = std::make_unique<render::SceneRenderer>(*engine_);
    log.info("OpenGL: " + render::GlEngine::driver_description());
    motion_.invalidate();
    const bool software = render::GlEngine::software_renderer();
    motion_.set_smooth_while_moving(!software);
    if (software) log.info("Software renderer: the view draws without multisampling while it moves");
  }
  const bool scene_changed = scene_dirty_;
  if (scene_dirty_) rebuild(document, layers, log);

  const ImVec2 size = ImGui::GetContentRegionAvail();
  const int width = std::max(16, int(size.x)), height = std::max(16, int(size.y));
  aspect_ = float(width) / float(height);
  last_width_ = float(width);
  last_height_ = float(height);
  // A fit waits for something to fit: while the first layers still build,
  // the scene can be empty, and fitting nothing would leave the camera
  // where it was.
  const render::Bounds bounds = fit_pending_ ? renderer_->bounds(scene_) : render::Bounds{};
  if (fit_pending_ && !bounds.empty()) {
    camera_.fit(bounds, aspect_);
    framed_ = bounds;
    fit_pending_ = false;
    focus_.reset();
  }
  // Now that the origin of the uploaded scene is known.
  if (focus_) {
    apply_focus();
    focus_.reset();
  }
  render::FrameSettings frame;
  frame.width = width;
  frame.height = height;
  frame.camera = camera_;
  frame.scale_bar = scale_bar_;
  const FramePlan plan = motion_.plan(camera_.view_matrix(), width, height, scene_changed);
  if (plan.redraw) {
    engine_->set_samples(plan.samples);
    renderer_->draw(scene_, frame);
  }
  for (const std::string& e : engine_->take_errors()) log.error(e);
  // A picture waits for the layers' builds; one that shows no progress for
  // the builder's patience is left out, and the picture says so.
  if (picture_ && !layers.building()) {
    for (const std::string& stuck : layers.stuck_layers())
      log.error("picture " + picture_->path + " drawn without " + stuck +
                ": its build does not return");
    write_picture(log);
    // The viewport shows its own frame again, drawn at once.
    const FramePlan again = motion_.plan(camera_.view_matrix(), width, height, true);
    engine_->set_samples(again.samples);
    renderer_->draw(scene_, frame);
  }

  // The texture's row 0 is the bottom: flip with the uv coordinates.
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  image_x_ = origin.x;
  image_y_ = origin.y;
  ImGui::InvisibleButton("##viewport", ImVec2(float(width), float(height)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  handle_mouse(float(width), float(height));
  // A click, not the end of an orbit drag.
  if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && dragged_ < 3.0f &&
      !left_captured_) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    pick_at(document, mouse.x - origin.x, mouse.y - origin.y, float(width), float(height));
  }
  add_opaque_image(ImGui::GetWindowDrawList(), engine_->colour_texture(), origin,
                   ImVec2(origin.x + width, origin.y + height), ImVec2(0, 1), ImVec2(1, 0));
  if (scene_.empty()) {
    const char* hint = "Empty document: File > Open a model or File > Import a surface (OBJ, STL, OFF)";
    const ImVec2 text = ImGui::CalcTextSize(hint);
    ImGui::GetWindowDrawList()->AddText(
        ImVec2(origin.x + 0.5f * (width - text.x), origin.y + 0.5f * (height - text.y)),
        IM_COL32(220, 224, 230, 200), hint);
  }
  if (overlay_) overlay_(*this);
}

}  // namespace adit::gui
