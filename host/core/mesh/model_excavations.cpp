#include "core/mesh/model_excavations.h"

#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>
#include <adit/importer.h>
#include <adit/mesher.h>

namespace adit::core {
namespace {

std::vector<TriangleSurface> imported_surfaces(const ExcavationSpec& excavation,
                                               const PluginRegistry& registry,
                                               Progress& progress) {
  const ComponentEntry* entry = nullptr;
  if (excavation.importer.empty()) {
    entry = &registry.importer_for_file(excavation.surface);
  } else {
    entry = registry.find(excavation.importer);
    if (!entry || entry->kind != Kind::Importer)
      registry.create<Importer>(excavation.importer);  // throws, listing the importers
  }
  const std::shared_ptr<Importer> importer = registry.create<Importer>(entry->id);
  const ParamValues params = default_values(entry->parameters);
  ImportedData data =
      call_plugin(entry->id, [&] { return importer->read(excavation.surface, params, progress); });
  if (data.surfaces.empty())
    throw Error("excavation '" + excavation.name + "': " + excavation.surface +
                " holds no triangle surface");
  for (TriangleSurface& s : data.surfaces)
    if (s.name.empty() || data.surfaces.size() == 1) s.name = excavation.name;
  return std::move(data.surfaces);
}

}  // namespace

ModelExcavation model_excavation(const Model& model, const ExcavationSpec& excavation,
                                 const PluginRegistry& registry, Progress& progress) {
  ModelExcavation result;
  result.name = excavation.name;
  if (!excavation.surface.empty()) {
    result.surfaces = imported_surfaces(excavation, registry, progress);
    return result;
  }
  if (excavation.recipe.empty())
    throw Error("excavation '" + excavation.name + "': neither a surface file nor a recipe");
  const MesherFactory meshers = [&registry](const std::string& id) -> std::shared_ptr<const Mesher> {
    return registry.create<Mesher>(id);
  };
  result.from_recipe = true;
  result.build = call_plugin(excavation.name,
                             [&] { return build_excavation(model, excavation, meshers, progress); });
  result.surfaces.push_back(result.build.surface);
  return result;
}

std::vector<TriangleSurface> model_excavation_surfaces(const Model& model,
                                                       const PluginRegistry& registry,
                                                       Progress& progress) {
  std::vector<TriangleSurface> surfaces;
  for (const ExcavationSpec& excavation : model.excavations) {
    ModelExcavation built = model_excavation(model, excavation, registry, progress);
    for (TriangleSurface& s : built.surfaces) surfaces.push_back(std::move(s));
  }
  if (surfaces.empty()) throw Error("the model has no excavations to analyse");
  return surfaces;
}

}  // namespace adit::core
