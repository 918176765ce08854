// Modelling drawn over the viewport's picture with ImGui's draw list: the
// work plane's grid, the polyline being drawn with a rubber band to the
// snapped cursor, and handles on the vertices of the selected polyline
// set, which can be dragged on the work plane. The mouse rays come from the
// viewport's camera, so what is drawn is where a click lands.
#include "gui/app.h"
#include "gui/panels.h"

#include "core/modelling/work_plane.h"
#include "render/picking.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <optional>

namespace adit::gui {
namespace {

constexpr float kHandleRadius = 7.0f;  // px: how near the mouse must be to grab a vertex

// Model points to the viewport's screen pixels, as the renderer and
// pick_ray see them (same camera, same scene origin).
class Projector {
 public:
  explicit Projector(const Viewport& viewport) : viewport_(viewport) {
    const render::Camera& camera = viewport.camera();
    eye_ = viewport.scene_origin() + to_vec3(camera.eye());
    right_ = to_vec3(camera.right());
    up_ = to_vec3(camera.up());
    forward_ = to_vec3(camera.forward());
    tan_half_ = std::tan(0.5 * camera.vertical_fov());
    near_ = 1e-3 * camera.distance();
    rect_ = viewport.image_rect();
    orthographic_ = camera.orthographic();
    half_height_ = camera.half_height();
    // Orthographic rays start this far behind the eye (render::pick_ray).
    ray_back_ = 100.0 * camera.distance();
  }

  // Where the line of sight to p starts (the eye, or in an orthographic
  // view the point on the pick rays' starting plane behind p).
  Vec3 eye_for(Vec3 p) const {
    if (!orthographic_) return eye_;
    return p - (camera_space(p).z + ray_back_) * forward_;
  }
  // The angle one pixel spans at the centre of the picture, seen from the
  // pick ray's start.
  double pixel_angle() const {
    const double pixels = std::max(double(rect_[3]), 1.0);
    if (orthographic_)
      return 2.0 * half_height_ / pixels / (ray_back_ + viewport_.camera().distance());
    return 2.0 * tan_half_ / pixels;
  }

  Vec3 camera_space(Vec3 p) const {
    const Vec3 d = p - eye_;
    return {dot(d, right_), dot(d, up_), dot(d, forward_)};
  }
  ImVec2 screen(Vec3 c) const {  // c in camera space, c.z > 0 (perspective)
    const double aspect = rect_[2] / std::max(rect_[3], 1.0f);
    const double scale = orthographic_ ? half_height_ : c.z * tan_half_;
    const double x = c.x / (scale * aspect), y = c.y / scale;
    return ImVec2(rect_[0] + float(0.5 * (x + 1.0) * rect_[2]),
                  rect_[1] + float(0.5 * (1.0 - y) * rect_[3]));
  }
  std::optional<ImVec2> point(Vec3 p) const {
    const Vec3 c = camera_space(p);
    if (c.z <= near_ && !orthographic_) return std::nullopt;
    return screen(c);
  }
  // The part of segment a-b in front of the camera.
  bool segment(Vec3 a, Vec3 b, ImVec2& sa, ImVec2& sb) const {
    Vec3 ca = camera_space(a), cb = camera_space(b);
    if (orthographic_) {  // no vanishing point: nothing to clip
      sa = screen(ca);
      sb = screen(cb);
      return true;
    }
    if (ca.z <= near_ && cb.z <= near_) return false;
    if (ca.z < near_) ca = ca + ((near_ - ca.z) / (cb.z - ca.z)) * (cb - ca);
    if (cb.z < near_) cb = cb + ((near_ - cb.z) / (ca.z - cb.z)) * (ca - cb);
    sa = screen(ca);
    sb = screen(cb);
    return true;
  }
  render::Ray ray(ImVec2 mouse) const {
    const float ndc_x = 2.0f * (mouse.x - rect_[0]) / std::max(rect_[2], 1.0f) - 1.0f;
    const float ndc_y = 1.0f - 2.0f * (mouse.y - rect_[1]) / std::max(rect_[3], 1.0f);
    return render::pick_ray(viewport_.camera(), viewport_.scene_origin(), ndc_x, ndc_y,
                            rect_[2] / std::max(rect_[3], 1.0f));
  }

 private:
  static Vec3 to_vec3(glm::vec3 v) { return {v.x, v.y, v.z}; }
  const Viewport& viewport_;
  Vec3 eye_, right_, up_, forward_;
  double tan_half_ = 0.4, near_ = 1e-3;
  std::array<float, 4> rect_{};
  bool orthographic_ = false;
  double half_height_ = 1.0, ray_back_ = 1.0;
};

void draw_grid(App& app, const Projector& project, const Viewport& viewport, ImDrawList* draw) {
  const WorkPlaneTool& tool = app.modelling.tool;
  const core::WorkPlane plane = work_plane(tool.settings, app.document.settings().axes);
  // About the view centre on the plane (or the camera target's projection).
  const std::array<float, 4> rect = viewport.image_rect();
  const render::Ray centre_ray =
      project.ray(ImVec2(rect[0] + 0.5f * rect[2], rect[1] + 0.5f * rect[3]));
  const Vec3 centre =
      core::intersect(plane, centre_ray.origin, centre_ray.direction).value_or(viewport.target());
  const double half = 1.5 * viewport.camera_distance();
  for (const core::GridLine& line : core::grid_lines(plane, centre, half, tool.settings.spacing)) {
    ImVec2 a, b;
    if (!project.segment(line.a, line.b, a, b)) continue;
    draw->AddLine(a, b, line.major ? IM_COL32(150, 200, 255, 120) : IM_COL32(150, 200, 255, 45),
                  1.0f);
  }
}

// on_vertex: the cursor is snapped to an existing vertex (a square marker
// instead of the grid's circle).
void draw_drawing(App& app, const Projector& project, std::optional<Vec3> cursor, bool on_vertex,
                  ImDrawList* draw) {
  const WorkPlaneTool& tool = app.modelling.tool;
  const std::vector<Vec3>& points = tool.points();
  const ImU32 colour = IM_COL32(255, 140, 60, 255);
  ImVec2 a, b;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (project.segment(points[i], points[i + 1], a, b)) draw->AddLine(a, b, colour, 2.5f);
  if (cursor && !points.empty()) {
    if (project.segment(points.back(), *cursor, a, b))
      draw->AddLine(a, b, IM_COL32(255, 140, 60, 150), 1.5f);
    if (tool.closed && points.size() >= 2 && project.segment(*cursor, points.front(), a, b))
      draw->AddLine(a, b, IM_COL32(255, 140, 60, 80), 1.0f);
  }
  for (Vec3 p : points)
    if (auto s = project.point(p)) draw->AddCircleFilled(*s, 4.0f, colour);
  if (cursor) {
    if (auto s = project.point(*cursor)) {
      if (on_vertex)
        draw->AddRect(ImVec2(s->x - 6.0f, s->y - 6.0f), ImVec2(s->x + 6.0f, s->y + 6.0f),
                      IM_COL32(120, 230, 255, 240), 0.0f, 0, 2.0f);
      else
        draw->AddCircle(*s, 6.0f, IM_COL32(255, 255, 255, 220), 0, 1.5f);
      char text[96];
      std::snprintf(text, sizeof text, "%.3f, %.3f, %.3f", cursor->x, cursor->y, cursor->z);
      draw->AddText(ImVec2(s->x + 10.0f, s->y + 8.0f), IM_COL32(255, 255, 255, 230), text);
    }
  }
}

// The handle under the mouse among the selected set's vertices. Handles a
// surface hides are drawn hollow and faint (they can still be grabbed).
std::optional<WorkPlaneTool::Handle> handle_under(App& app, const Viewport& viewport,
                                                  const Projector& project, ImVec2 mouse,
                                                  ImDrawList* draw) {
  const core::Entity* entity = app.document.find(app.selected);
  const auto* set = entity ? std::get_if<core::PolylineSetData>(&entity->data) : nullptr;
  if (!set) return std::nullopt;
  std::optional<WorkPlaneTool::Handle> best;
  float best_distance = kHandleRadius;
  const auto& dragged = app.modelling.tool.dragged();
  // Occlusion costs a ray per handle against every opaque triangle: past a
  // budget (a big imported set over a big model) every handle is drawn as
  // visible rather than stall the frame (2e6 tests: about 10 ms).
  std::size_t handles = 0;
  for (const Polyline& line : set->polylines) handles += line.points.size();
  const bool test_occlusion =
      double(handles) * double(render::opaque_triangle_count(viewport.scene())) <= 2e6;
  for (std::size_t i = 0; i < set->polylines.size(); ++i) {
    for (std::size_t v = 0; v < set->polylines[i].points.size(); ++v) {
      const auto s = project.point(set->polylines[i].points[v]);
      if (!s) continue;
      const bool active = dragged && dragged->polyline == i && dragged->vertex == v;
      const Vec3 p = set->polylines[i].points[v];
      const Vec3 from = project.eye_for(p), to = p - from;
      const bool hidden = test_occlusion && !active &&
                          render::point_hidden(viewport.scene(), from, p, 1e-5 * norm(to));
      const ImVec2 lo(s->x - 3.5f, s->y - 3.5f), hi(s->x + 3.5f, s->y + 3.5f);
      if (hidden)
        draw->AddRect(lo, hi, IM_COL32(255, 220, 90, 110));
      else
        draw->AddRectFilled(lo, hi,
                            active ? IM_COL32(255, 140, 60, 255) : IM_COL32(255, 220, 90, 230));
      const float d = std::hypot(s->x - mouse.x, s->y - mouse.y);
      if (d < best_distance) {
        best_distance = d;
        best = WorkPlaneTool::Handle{entity->id, i, v};
      }
    }
  }
  if (best) {
    const auto s = project.point(set->polylines[best->polyline].points[best->vertex]);
    draw->AddRect(ImVec2(s->x - 6.0f, s->y - 6.0f), ImVec2(s->x + 6.0f, s->y + 6.0f),
                  IM_COL32(255, 255, 255, 255));
  }
  return best;
}

void finish_drawing(App& app) {
  try {
    app.selected = app.modelling.tool.finish(app.undo_stack, app.document);
  } catch (const std::exception& e) {
    app.log.error(e.what());
  }
}

}  // namespace

void draw_modelling_overlay(App& app, Viewport& viewport) {
  WorkPlaneTool& tool = app.modelling.tool;
  const adit::Axes& axes = app.document.settings().axes;
  const Projector project(viewport);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const std::array<float, 4> rect = viewport.image_rect();
  draw->PushClipRect(ImVec2(rect[0], rect[1]), ImVec2(rect[0] + rect[2], rect[1] + rect[3]), true);
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  const render::Ray ray = project.ray(io.MousePos);

  if (tool.drawing() || tool.show_grid) draw_grid(app, project, viewport, draw);
  bool capture = false;
  if (tool.drawing()) {
    capture = true;
    tool.vertex_snap_angle = kHandleRadius * project.pixel_angle();
    // One search of the document's vertices a frame: the grid when none is near.
    const std::optional<Vec3> snapped =
        hovered ? tool.vertex_snap(&app.document, ray.origin, ray.direction) : std::nullopt;
    const bool on_vertex = snapped.has_value();
    const std::optional<Vec3> cursor = snapped   ? snapped
                                       : hovered ? tool.vertex_for(axes, ray.origin, ray.direction)
                                                 : std::nullopt;
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      finish_drawing(app);
    } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      tool.click(axes, ray.origin, ray.direction, &app.document);
    }
    if (!io.WantTextInput) {
      if (ImGui::IsKeyPressed(GLFW_KEY_ENTER, false) ||
          ImGui::IsKeyPressed(GLFW_KEY_KP_ENTER, false))
        finish_drawing(app);
      else if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false))
        tool.cancel();
      else if (ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false))
        tool.remove_last();
    }
    if (tool.drawing()) draw_drawing(app, project, cursor, on_vertex, draw);
  } else {
    const auto handle = handle_under(app, viewport, project, io.MousePos, draw);
    if (tool.dragging()) {
      capture = true;
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
          try {
            tool.drag(app.undo_stack, app.document, ray.origin, ray.direction);
          } catch (const std::exception& e) {
            app.log.error(e.what());
            tool.end_drag(app.undo_stack);
          }
        }
      } else {
        tool.end_drag(app.undo_stack);  // one undo step; the meshes follow now
      }
    } else if (handle && hovered) {
      capture = true;
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const auto& set = std::get<core::PolylineSetData>(app.document.at(handle->set).data);
        tool.begin_drag(*handle, set.polylines[handle->polyline].points[handle->vertex]);
      }
    }
  }
  draw->PopClipRect();
  viewport.capture_left_button(capture);
}

}  // namespace adit::gui
