#include "core/modelling/recipe_parts.h"

#include "core/document/commands.h"
#include "core/mesh/excavation_builder.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/error.h>


namespace adit::core {
namespace {

void check_inputs(const Document& document, const PartRecipe& recipe, const std::string& verb) {
  if (recipe.inputs.empty()) throw Error(verb + ": select at least one polyline set");
  for (EntityId id : recipe.inputs) {
    const Entity* entity = document.find(id);
    if (!entity) throw Error(verb + ": input " + std::to_string(id) + " does not exist");
    if (entity->kind() != EntityKind::PolylineSet)
      throw Error(verb + ": '" + entity->name + "' is a " + entity_kind_name(entity->kind()) +
                  ", not a polyline set");
  }
  for (const auto& [name, value] : recipe.overrides.all()) {
    bool known = false;
    for (const ParamDesc& d : recipe.parameter_descs) known |= d.name == name;
    if (!known) throw Error(verb + ": " + recipe.plugin + " has no parameter '" + name + "'");
  }
  if (recipe.excavation == kNoEntity) return;
  const Entity* excavation = document.find(recipe.excavation);
  const auto* data = excavation ? std::get_if<ExcavationData>(&excavation->data) : nullptr;
  if (!data) throw Error(verb + ": the chosen excavation does not exist");
  if (!data->surface_file.empty())
    throw Error(verb + ": excavation '" + excavation->name + "' is read from " + data->surface_file +
                "; only excavations built from parts take new parts");
}

// Closing the ends takes the extrusion's open boundary at both ends, so
// it needs one closed contour (input 1), along its normal or a path.
void check_closable(const Document& document, const PartRecipe& recipe, const std::string& verb) {
  if (recipe.plugin != "adit.mesher.extrusion" || recipe.inputs.size() > 2)
    throw Error(verb + ": closing the ends needs an extrusion of one contour (along its normal or a path)");
  const auto& set = std::get<PolylineSetData>(document.at(recipe.inputs[0]).data);
  if (set.polylines.size() != 1 || !set.polylines[0].closed)
    throw Error(verb + ": closing the ends needs one closed contour in '" + document.at(recipe.inputs[0]).name + "'");
}

}  // namespace

std::string recipe_verb(const std::string& plugin) {
  if (plugin == "adit.mesher.extrusion") return "Extrude";
  if (plugin == "adit.mesher.skin") return "Skin";
  if (plugin == kFacerId) return "Face";
  return "Add part";
}

CreatedPart add_recipe_part(UndoStack& stack, Document& document, const PartRecipe& recipe) {
  const std::string verb = recipe_verb(recipe.plugin);
  check_inputs(document, recipe, verb);

  SurfacePartData part;
  part.plugin = recipe.plugin;
  part.parameters = default_values(recipe.parameter_descs);
  for (const auto& [name, value] : recipe.overrides.all()) part.parameters.set(name, value);
  for (EntityId id : recipe.inputs) part.inputs.push_back({id, std::nullopt});
  const double part_element_size = recipe.close_ends ? part.parameters.real("element_size") : 0.0;
  const std::string part_name = recipe.part_name.empty()
                                    ? verb + " " + document.at(recipe.inputs.front()).name
                                    : recipe.part_name;
  if (recipe.close_ends) check_closable(document, recipe, verb);

  CreatedPart created;
  stack.begin_macro(verb);
  try {
    created.excavation = recipe.excavation;
    if (created.excavation == kNoEntity) {
      auto add = std::make_unique<AddEntityCommand>(
          document.unique_name(EntityKind::Excavation, recipe.new_excavation), ExcavationData{});
      AddEntityCommand* added = add.get();
      stack.push(std::move(add));
      created.excavation = added->id();
    }
    part.excavation = created.excavation;
    auto add = std::make_unique<AddEntityCommand>(document.unique_name(EntityKind::SurfacePart, part_name),
                                                  std::move(part));
    AddEntityCommand* added = add.get();
    stack.push(std::move(add));
    created.part = added->id();
    EntityData excavation = document.at(created.excavation).data;
    std::get<ExcavationData>(excavation).parts.push_back(created.part);
    if (recipe.close_ends) {
      // Both ends are the extrusion's open boundary as built, so they follow
      // every later edit of the contour or path. The builder hands those
      // loops against the extrusion's triangles: right-hand faces continue
      // its (outward) orientation at either end.
      const std::string contour = document.at(recipe.inputs[0]).name;
      for (BoundaryEnd end : {BoundaryEnd::Near, BoundaryEnd::Far}) {
        SurfacePartData face;
        face.excavation = created.excavation;
        face.plugin = kFacerId;
        face.parameters.set("element_size", part_element_size);
        face.parameters.set("rock_direction", std::string("right-hand"));
        PartInputRef input;
        input.boundary_of = created.part;
        input.end = end;
        face.inputs.push_back(input);
        auto add_face = std::make_unique<AddEntityCommand>(
            document.unique_name(EntityKind::SurfacePart,
                                 "Face " + contour + (end == BoundaryEnd::Near ? " near end" : " far end")),
            std::move(face));
        AddEntityCommand* added_face = add_face.get();
        stack.push(std::move(add_face));
        created.end_faces.push_back(added_face->id());
        std::get<ExcavationData>(excavation).parts.push_back(added_face->id());
      }
    }
    stack.push(std::make_unique<SetEntityDataCommand>(created.excavation, std::move(excavation), verb));
  } catch (...) {
    stack.end_macro();
    throw;
  }
  stack.end_macro();
  return created;
}

}  // namespace adit::core
