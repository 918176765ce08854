#include "core/document/document_model.h"

#include "core/document/level_plan_entries.h"
#include "core/model/grid_lattice.h"

#include <adit/error.h>

#include <map>
#include <optional>
#include <set>

namespace adit::core {

void load_into_document(const Model& model, Document& document, const ModelFileLoaders& loaders) {
  document.clear();
  DocumentSettings settings;
  settings.units = model.units;
  settings.axes = model.axes;
  settings.material = model.material;
  settings.materials = model.materials;
  settings.field_stress = model.field_stress;
  settings.analysis = model.analysis;
  settings.plugins = model.plugins;
  // Kept as read: a host with the importer and visualizer plugins opens them
  // (render/level_plans.h); either way they save as they came.
  for (const LevelPlanSpec& plan : model.level_plans)
    settings.level_plans.push_back({plan, kNoEntity, kNoEntity, {}});
  document.set_settings(std::move(settings));

  std::map<std::string, EntityId> sets;
  for (const PolylineSetSpec& set : model.polyline_sets)
    sets[set.name] = document.add(set.name, PolylineSetData{set.polylines});

  for (std::size_t i = 0; i < model.excavations.size(); ++i) {
    const ExcavationSpec& spec = model.excavations[i];
    ExcavationData excavation;
    excavation.surface_file = spec.surface;
    excavation.importer = spec.importer;
    if (!spec.surface.empty() && loaders.surface) excavation.mesh = loaders.surface(spec);
    const EntityId excavation_id = document.add(spec.name, excavation);
    for (std::size_t j = 0; j < spec.recipe.size(); ++j) {
      const RecipePart& part = spec.recipe[j];
      SurfacePartData data;
      data.excavation = excavation_id;
      data.plugin = part.plugin;
      data.parameters = part.parameters;
      for (std::size_t k = 0; k < part.inputs.size(); ++k) {
        const PartInput& input = part.inputs[k];
        PartInputRef ref;
        if (input.boundary_of) {
          // The earlier part of this excavation with that name (the reader
          // made sure there is exactly one).
          for (std::size_t e = 0; e < j && ref.boundary_of == kNoEntity; ++e)
            if (spec.recipe[e].name == input.boundary_of->part) ref.boundary_of = excavation.parts[e];
          if (ref.boundary_of == kNoEntity)
            throw Error("excavations[" + std::to_string(i) + "].recipe[" + std::to_string(j) + "].inputs[" +
                        std::to_string(k) + "].boundary_of: excavation '" + spec.name + "' has no part '" +
                        input.boundary_of->part + "' before part " + std::to_string(j + 1));
          ref.end = input.boundary_of->end;
        } else if (input.polyline) {
          ref.polyline = input.polyline;
        } else {
          auto it = sets.find(input.polyline_set);
          if (it == sets.end())
            throw Error("excavations[" + std::to_string(i) + "].recipe[" + std::to_string(j) +
                        "].inputs[" + std::to_string(k) + "]: no polyline set named '" +
                        input.polyline_set + "'");
          ref.polyline_set = it->second;
        }
        data.inputs.push_back(std::move(ref));
      }
      excavation.parts.push_back(document.add(part.name, std::move(data)));
    }
    if (!excavation.parts.empty()) document.set_data(excavation_id, excavation);
  }

  for (const GridSpec& spec : model.grids) document.add(spec.name, GridData{spec, make_grid(spec)});

  for (const DatasetSpec& spec : model.datasets) {
    DatasetData data;
    if (loaders.dataset) data = loaders.dataset(spec);
    data.source_file = spec.file;
    data.importer = spec.importer;
    data.parameters = spec.parameters;
    document.add(spec.name, std::move(data));
  }

  for (const VisualSpec& spec : model.visuals)
    document.add(spec.name, VisualLayerData{spec.plugin, spec.parameters, spec.visible});
}

namespace {

std::string set_name(const Document& document, EntityId id, const std::string& part_name) {
  const Entity* set = document.find(id);
  if (!set || set->kind() != EntityKind::PolylineSet)
    throw Error("surface part '" + part_name + "': its input polyline set " + std::to_string(id) +
                " no longer exists");
  for (EntityId other : document.ids(EntityKind::PolylineSet))
    if (other != id && document.at(other).name == set->name)
      throw Error("two polyline sets are named '" + set->name +
                  "'; rename one so the recipes can name their inputs");
  return set->name;
}

// The name a boundary reference saves: the earlier part of the same
// excavation, named once among the parts before this one.
std::string boundary_part_name(const Document& document, EntityId id, const Entity& part) {
  const std::string what = "surface part '" + part.name + "': its boundary_of part #" + std::to_string(id);
  const Entity* source = document.find(id);
  if (!source || source->kind() != EntityKind::SurfacePart) throw Error(what + " no longer exists");
  const EntityId excavation = std::get<SurfacePartData>(part.data).excavation;
  const Entity* owner = document.find(excavation);
  const auto* data = owner ? std::get_if<ExcavationData>(&owner->data) : nullptr;
  if (!data || std::get<SurfacePartData>(source->data).excavation != excavation)
    throw Error(what + " '" + source->name + "' is not in the same excavation");
  bool before = false;
  std::size_t named = 0;
  for (EntityId other : data->parts) {
    if (other == part.id) break;
    before |= other == id;
    if (const Entity* e = document.find(other)) named += e->name == source->name;
  }
  if (!before) throw Error(what + " '" + source->name + "' comes after it in the recipe");
  if (source->name.empty() || named != 1)
    throw Error(what + ": give it a name no other earlier part of the excavation has");
  return source->name;
}

RecipePart recipe_part(const Document& document, const Entity& entity) {
  const auto& data = std::get<SurfacePartData>(entity.data);
  RecipePart part;
  part.name = entity.name;
  part.plugin = data.plugin;
  part.parameters = data.parameters;
  for (const PartInputRef& ref : data.inputs) {
    PartInput input;
    if (ref.boundary_of != kNoEntity)
      input.boundary_of = BoundaryRef{boundary_part_name(document, ref.boundary_of, entity), ref.end};
    else if (ref.polyline)
      input.polyline = ref.polyline;
    else
      input.polyline_set = set_name(document, ref.polyline_set, entity.name);
    part.inputs.push_back(std::move(input));
  }
  return part;
}

}  // namespace

Model model_from_document(const Document& document) {
  Model model;
  const DocumentSettings& settings = document.settings();
  model.units = settings.units;
  model.axes = settings.axes;
  model.material = settings.material;
  model.materials = settings.materials;
  model.field_stress = settings.field_stress;
  model.analysis = settings.analysis;
  model.plugins = settings.plugins;
  for (const DocumentLevelPlan& plan : settings.level_plans)
    if (std::optional<LevelPlanSpec> spec = saved_level_plan(document, plan))
      model.level_plans.push_back(*spec);
  const std::set<EntityId> in_level_plans = level_plan_entities(document);

  for (EntityId id : document.ids()) {
    const Entity& entity = document.at(id);
    if (in_level_plans.count(id)) continue;
    if (auto* set = std::get_if<PolylineSetData>(&entity.data)) {
      model.polyline_sets.push_back({entity.name, set->polylines});
    } else if (auto* excavation = std::get_if<ExcavationData>(&entity.data)) {
      ExcavationSpec spec;
      spec.name = entity.name;
      spec.surface = excavation->surface_file;
      spec.importer = excavation->importer;
      for (EntityId part : excavation->parts)
        if (const Entity* p = document.find(part); p && p->kind() == EntityKind::SurfacePart)
          spec.recipe.push_back(recipe_part(document, *p));
      model.excavations.push_back(std::move(spec));
    } else if (auto* grid = std::get_if<GridData>(&entity.data)) {
      GridSpec spec = grid->spec;
      spec.name = entity.name;
      model.grids.push_back(spec);
    } else if (auto* dataset = std::get_if<DatasetData>(&entity.data)) {
      if (!dataset->source_file.empty())
        model.datasets.push_back(
            {entity.name, dataset->source_file, dataset->importer, dataset->parameters});
    } else if (auto* layer = std::get_if<VisualLayerData>(&entity.data)) {
      model.visuals.push_back({entity.name, layer->plugin, layer->parameters, layer->visible});
    }
  }
  return model;
}

std::vector<EntityId> saved_visual_layers(const Document& document) {
  const std::set<EntityId> in_level_plans = level_plan_entities(document);
  std::vector<EntityId> layers;
  for (EntityId id : document.ids(EntityKind::VisualLayer))
    if (!in_level_plans.count(id)) layers.push_back(id);
  return layers;
}

}  // namespace adit::core
