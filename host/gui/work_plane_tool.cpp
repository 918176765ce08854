#include "gui/work_plane_tool.h"

#include "core/modelling/polyline_commands.h"
#include "core/modelling/polyline_edits.h"
#include "core/modelling/vertex_snap.h"

#include <adit/error.h>

#include <cmath>

namespace adit::gui {

const char* plane_kind_name(PlaneKind kind) {
  switch (kind) {
    case PlaneKind::Plan: return "plan";
    case PlaneKind::NorthSouth: return "north-south";
    case PlaneKind::EastWest: return "east-west";
    case PlaneKind::PointNormal: return "point-normal";
  }
  return "";
}

const char* plane_offset_name(PlaneKind kind) {
  switch (kind) {
    case PlaneKind::Plan: return "elevation";
    case PlaneKind::NorthSouth: return "east";
    case PlaneKind::EastWest: return "north";
    case PlaneKind::PointNormal: return "";
  }
  return "";
}

std::optional<PlaneKind> parse_plane_kind(const std::string& name) {
  for (PlaneKind kind : {PlaneKind::Plan, PlaneKind::NorthSouth, PlaneKind::EastWest, PlaneKind::PointNormal})
    if (name == plane_kind_name(kind)) return kind;
  return std::nullopt;
}

core::WorkPlane work_plane(const WorkPlaneSettings& settings, const adit::Axes& axes) {
  switch (settings.kind) {
    case PlaneKind::Plan: return core::plan_plane(axes, settings.offset);
    case PlaneKind::NorthSouth: return core::north_south_section(axes, adit::from_enu(axes, {settings.offset, 0, 0}));
    case PlaneKind::EastWest: return core::east_west_section(axes, adit::from_enu(axes, {0, settings.offset, 0}));
    case PlaneKind::PointNormal: {
      const Vec3 n = settings.normal;
      const double n2 = dot(n, n);
      if (!(n2 > 0) || !std::isfinite(n2)) return core::plan_plane(axes, adit::to_enu(axes, settings.point).z);
      return core::plane_through(axes, settings.point, n);
    }
  }
  return core::plan_plane(axes, settings.offset);
}

core::WorkPlane work_plane_through(const WorkPlaneSettings& settings, const adit::Axes& axes, Vec3 point) {
  const Vec3 enu = adit::to_enu(axes, point);
  WorkPlaneSettings through = settings;
  through.point = point;
  through.offset = settings.kind == PlaneKind::Plan ? enu.z : settings.kind == PlaneKind::NorthSouth ? enu.x : enu.y;
  return work_plane(through, axes);
}

void WorkPlaneTool::start(core::EntityId into) {
  drawing_ = true;
  points_.clear();
  into_ = into;
}

void WorkPlaneTool::cancel() {
  drawing_ = false;
  points_.clear();
}

std::optional<Vec3> WorkPlaneTool::vertex_snap(const core::Document* document, Vec3 eye, Vec3 direction) const {
  if (!settings.snap_to_vertices) return std::nullopt;
  std::vector<Vec3> candidates = points_;
  if (document)
    for (core::EntityId id : document->ids(core::EntityKind::PolylineSet))
      for (const Polyline& line : std::get<core::PolylineSetData>(document->at(id).data).polylines)
        candidates.insert(candidates.end(), line.points.begin(), line.points.end());
  return core::nearest_vertex_on_ray(candidates, eye, direction, vertex_snap_angle);
}

std::optional<Vec3> WorkPlaneTool::vertex_for(const adit::Axes& axes, Vec3 eye, Vec3 direction,
                                              const core::Document* document) const {
  if (std::optional<Vec3> existing = vertex_snap(document, eye, direction)) return existing;
  const core::WorkPlane plane = work_plane(settings, axes);
  const std::optional<Vec3> hit = core::intersect(plane, eye, direction);
  if (!hit) return std::nullopt;
  return core::snap_to_grid(plane, *hit, settings.snap ? settings.spacing : 0.0);
}

bool WorkPlaneTool::click(const adit::Axes& axes, Vec3 eye, Vec3 direction, const core::Document* document) {
  const std::optional<Vec3> vertex = vertex_for(axes, eye, direction, document);
  if (!vertex) return false;
  if (points_.empty() || !(points_.back() == *vertex)) points_.push_back(*vertex);
  return true;
}

void WorkPlaneTool::remove_last() {
  if (!points_.empty()) points_.pop_back();
}

core::EntityId WorkPlaneTool::finish(core::UndoStack& stack, core::Document& document) {
  Polyline polyline;
  polyline.name = name;
  polyline.points = points_;
  // A closed polyline does not repeat its first point: clicking it again closes.
  if (closed && polyline.points.size() > 3 && polyline.points.back() == polyline.points.front())
    polyline.points.pop_back();
  polyline.closed = closed;
  if (polyline.points.size() < core::minimum_points(closed))
    throw Error("a " + std::string(closed ? "closed" : "open") + " polyline needs at least " +
                std::to_string(core::minimum_points(closed)) + " points; " + std::to_string(polyline.points.size()) +
                " drawn");
  const core::Entity* target = document.find(into_);
  core::EntityId set = into_;
  if (!target || target->kind() != core::EntityKind::PolylineSet)
    set = core::add_polyline_set(stack, document, name, std::move(polyline));
  else
    core::add_polyline(stack, document, into_, std::move(polyline));
  cancel();
  return set;
}

void WorkPlaneTool::begin_drag(const Handle& handle, Vec3 start) {
  drag_ = handle;
  drag_start_ = start;
  drag_plane_.reset();
}

void WorkPlaneTool::drag(core::UndoStack& stack, core::Document& document, Vec3 eye, Vec3 direction) {
  if (!drag_) return;
  const adit::Axes& axes = document.settings().axes;
  const core::PolylineSetData& set = core::polyline_set(document, drag_->set);
  if (!drag_plane_) {
    if (drag_->polyline < set.polylines.size())
      drag_plane_ = core::polyline_plane(axes, set.polylines[drag_->polyline].points, drag_start_);
    if (!drag_plane_) drag_plane_ = work_plane_through(settings, axes, drag_start_);
  }
  const core::WorkPlane& plane = *drag_plane_;
  const std::optional<Vec3> hit = core::intersect(plane, eye, direction);
  if (!hit) return;
  const Vec3 to = core::snap_to_grid(plane, *hit, settings.snap ? settings.spacing : 0.0);
  if (drag_->polyline < set.polylines.size() && drag_->vertex < set.polylines[drag_->polyline].points.size() &&
      set.polylines[drag_->polyline].points[drag_->vertex] == to)
    return;  // nothing moved: no command
  core::move_vertex(stack, document, drag_->set, drag_->polyline, drag_->vertex, to, true);
}

void WorkPlaneTool::end_drag(core::UndoStack& stack) {
  if (drag_) core::end_vertex_drag(stack);
  drag_.reset();
  drag_plane_.reset();
}

}  // namespace adit::gui
