// The desktop program's modelling state and actions, without ImGui: the
// work-plane tool, the New polyline and Extrude / Skin / Face forms, and
// the RecipeFollower that re-meshes an excavation when a polyline or part
// of its recipe changes. The panels (modelling_panel.cpp,
// polyline_editor.cpp, viewport_overlay.cpp) draw and call these.
#pragma once

#include "core/document/undo_stack.h"
#include "core/modelling/recipe_follower.h"
#include "core/modelling/recipe_parts.h"
#include "core/plugins/plugin_registry.h"
#include "gui/work_plane_tool.h"

#include <memory>
#include <string>
#include <vector>

namespace adit::gui {

class Log;
class Worker;

// File > New polyline: coordinates typed one point a line.
struct TypedPolylineForm {
  bool open = false;
  std::string name = "polyline";
  std::string text;
  bool closed = true;
  core::EntityId into = core::kNoEntity;  // add to this set instead of a new one
  std::string error;                      // the last refusal, shown under the text
};

// Geometry > Extrude / Skin / Face: the mesher, its inputs in order, where
// the part goes and the form's parameter values.
struct RecipeForm {
  bool open = false;
  std::string plugin;
  std::vector<core::EntityId> inputs;
  core::EntityId excavation = core::kNoEntity;  // kNoEntity: a new one
  std::string new_excavation = "excavation";
  ParamValues values;
  bool close_ends = true;  // extrusions of one contour: faces at both ends
  std::string error;
};

class Modelling {
 public:
  Modelling(core::Document& document, core::UndoStack& stack, const core::PluginRegistry& registry, Log& log);

  WorkPlaneTool tool;
  TypedPolylineForm typed;
  RecipeForm form;
  bool draw_window_open = false;

  // The typed polyline as a new set (or added to typed.into): one undo
  // step; returns the set, or kNoEntity with typed.error set.
  core::EntityId add_typed_polyline();
  // Opens the form for that mesher with `selected` as the first input when
  // it is a polyline set, and the excavation of a selected part or
  // excavation as the target.
  void open_recipe_form(const std::string& plugin, core::EntityId selected);
  // The form's part (one undo step); part kNoEntity with form.error set
  // when refused.
  core::CreatedPart create_part();
  // The form is an extrusion of one closed contour (along its normal or a
  // path), so form.close_ends applies (two faces on its open ends).
  bool can_close_ends() const;

  // Per frame: re-meshes the excavations whose recipes changed, on the
  // worker (when it is free; the new meshes are written when the job has
  // finished), unless a vertex drag or a field edit is in progress (then
  // when it ends).
  void rebuild_meshes(Worker& worker);
  void hold_rebuild() { held_ = true; }  // a field is being dragged this frame
  // A model was just opened with its meshes built.
  void forget_pending() { follower_->forget_pending(); }
  bool rebuild_pending() const { return follower_->pending(); }

 private:
  core::Document& document_;
  core::UndoStack& stack_;
  const core::PluginRegistry& registry_;
  Log& log_;
  std::unique_ptr<core::RecipeFollower> follower_;
  bool held_ = false;
  // The jobs on the worker; still set when it did not finish (cancelled).
  std::shared_ptr<std::vector<core::RecipeFollower::Job>> running_;
};

}  // namespace adit::gui
