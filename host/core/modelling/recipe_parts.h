// Making a surface part from selected polyline sets (Extrude, Skin, Face in
// the desktop program): one undoable step that adds the part, and a new
// excavation when asked, and lists the part in its excavation's recipe.
// The mesh itself is built by the RecipeFollower (recipe_follower.h).
#pragma once

#include "core/document/undo_stack.h"

#include <adit/parameters.h>

#include <string>
#include <vector>

namespace adit::core {

struct PartRecipe {
  std::string plugin;                        // mesher id, e.g. "adit.mesher.extrusion"
  std::vector<ParamDesc> parameter_descs;    // the mesher's parameters()
  ParamValues overrides;                     // the form's values (names must be known)
  std::vector<EntityId> inputs;              // polyline sets, in the mesher's order
  EntityId excavation = kNoEntity;           // an existing excavation, or
  std::string new_excavation = "excavation";  // the name of a new one
  std::string part_name;                     // "" = after the verb and first input
  // Extrusion of one closed contour (along its normal or a path): in the
  // same step, two facer parts closing both ends, each on the extrusion's
  // open boundary ({"boundary_of": part, "end": "near" / "far"}), so the
  // faces follow any later edit of the contour or path.
  bool close_ends = false;
};

struct CreatedPart {
  EntityId part = kNoEntity;
  EntityId excavation = kNoEntity;
  std::vector<EntityId> end_faces;  // with close_ends: the two facer parts
};

// "Extrude", "Skin", "Face" for the three meshers, "Add part" otherwise.
std::string recipe_verb(const std::string& plugin);

// Throws adit::Error (nothing pushed) for no inputs, an input that is not a
// polyline set, an unknown parameter name, or an excavation that is read
// from a surface file, and close_ends for anything but an extrusion of one
// closed contour.
CreatedPart add_recipe_part(UndoStack& stack, Document& document, const PartRecipe& recipe);

}  // namespace adit::core
