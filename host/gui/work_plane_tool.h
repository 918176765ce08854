// Drawing polylines on a work plane and dragging vertices, without ImGui
// (viewport_overlay.cpp feeds it rays from the mouse): clicks add vertices
// snapped to an existing vertex near the mouse (of any polyline, or of the
// drawing itself, so clicking the first point lands exactly on it) or else
// to the plane's grid; finishing adds the polyline as one undo step. A
// dragged vertex moves in its polyline's own plane when the polyline is
// planar (a plan contour stays at its elevation, a section in its
// section), else on the plane of the chosen orientation through its
// starting position; the drag is one undo step.
#pragma once

#include "core/document/undo_stack.h"
#include "core/modelling/work_plane.h"

#include <adit/geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::gui {

enum class PlaneKind { Plan, NorthSouth, EastWest, PointNormal };
const char* plane_kind_name(PlaneKind kind);    // "plan", "north-south", "east-west", "point-normal"
const char* plane_offset_name(PlaneKind kind);  // "elevation", "east", "north" ("" for point-normal)
std::optional<PlaneKind> parse_plane_kind(const std::string& name);

struct WorkPlaneSettings {
  PlaneKind kind = PlaneKind::Plan;
  double offset = 0.0;   // m: elevation of a plan, east of a north-south section, north of an east-west one
  double spacing = 1.0;  // m between grid lines
  bool snap = true;      // clicks go to the nearest grid node
  Vec3 point;            // point-normal: a point of the plane and its normal (model coordinates)
  Vec3 normal{0, 0, 1};
  bool snap_to_vertices = true;  // clicks go first to an existing vertex near the mouse
};

// A zero or non-finite normal of a point-normal plane falls back to a plan
// through the point (the form is being typed).
core::WorkPlane work_plane(const WorkPlaneSettings& settings, const adit::Axes& axes);
// The same orientation through `point` (the plane a vertex is dragged on).
core::WorkPlane work_plane_through(const WorkPlaneSettings& settings, const adit::Axes& axes, Vec3 point);

class WorkPlaneTool {
 public:
  WorkPlaneSettings settings;
  bool closed = true;
  std::string name = "polyline";
  bool show_grid = false;  // also when not drawing
  // How near, in angle seen from the eye, a vertex must be for a click to
  // snap to it (radians; the viewport sets a few pixels' worth each frame).
  double vertex_snap_angle = 0.012;

  bool drawing() const { return drawing_; }
  const std::vector<Vec3>& points() const { return points_; }
  // Starts a drawing; it becomes a new polyline set, or is added to the
  // set `into` (the polyline editor's Draw button).
  void start(core::EntityId into = core::kNoEntity);
  void cancel();
  core::EntityId target_set() const { return into_; }
  void set_target_set(core::EntityId into) { into_ = into; }
  // The existing vertex a click along this ray snaps to: of the document's
  // polyline sets (when given) or of the drawing; nullopt when none is near
  // or vertex snapping is off.
  std::optional<Vec3> vertex_snap(const core::Document* document, Vec3 eye, Vec3 direction) const;
  // Where a click along this ray would put a vertex: that snapped vertex,
  // else the plane's grid node (nullopt: the ray misses the plane).
  std::optional<Vec3> vertex_for(const adit::Axes& axes, Vec3 eye, Vec3 direction,
                                 const core::Document* document = nullptr) const;
  // Adds that vertex; false when the ray misses. A click on the last
  // vertex again (a double click) adds nothing.
  bool click(const adit::Axes& axes, Vec3 eye, Vec3 direction, const core::Document* document = nullptr);
  void remove_last();
  // Adds the drawing as a new polyline set named `name`, or to the target
  // set when it still exists, as one undo step, and stops drawing; returns
  // the set. Throws adit::Error (and keeps drawing) for too few points.
  core::EntityId finish(core::UndoStack& stack, core::Document& document);

  struct Handle {
    core::EntityId set = core::kNoEntity;
    std::size_t polyline = 0, vertex = 0;
  };
  void begin_drag(const Handle& handle, Vec3 start);
  bool dragging() const { return drag_.has_value(); }
  const std::optional<Handle>& dragged() const { return drag_; }
  // Moves the dragged vertex to where the ray meets its drag plane.
  void drag(core::UndoStack& stack, core::Document& document, Vec3 eye, Vec3 direction);
  void end_drag(core::UndoStack& stack);

 private:
  bool drawing_ = false;
  std::vector<Vec3> points_;
  core::EntityId into_ = core::kNoEntity;
  std::optional<Handle> drag_;
  Vec3 drag_start_;
  std::optional<core::WorkPlane> drag_plane_;  // chosen at the drag's first move
};

}  // namespace adit::gui
