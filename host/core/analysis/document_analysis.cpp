#include "core/analysis/document_analysis.h"

#include "core/model/field_stress.h"
#include "core/model/grid_lattice.h"

#include <adit/error.h>

namespace adit::core {

FieldStress document_field_stress(const DocumentSettings& settings) {
  return to_field_stress(settings.field_stress, settings.axes);
}

std::vector<Grid3D> document_grids(const Document& document) {
  std::vector<Grid3D> grids;
  for (EntityId id : document.ids(EntityKind::Grid)) {
    const Entity& entity = document.at(id);
    Grid3D grid = make_grid(std::get<GridData>(entity.data).spec);
    grid.name = entity.name;
    grids.push_back(std::move(grid));
  }
  return grids;
}

AnalysisRequest document_analysis_request(const Document& document) {
  AnalysisRequest request;
  for (EntityId id : document.ids(EntityKind::Excavation)) {
    const Entity& entity = document.at(id);
    const auto& excavation = std::get<ExcavationData>(entity.data);
    if (excavation.mesh.triangles.empty())
      throw Error("excavation '" + entity.name + "' has no assembled mesh to analyse");
    TriangleSurface wall = excavation.mesh;
    wall.name = entity.name;
    // Old results on the input mesh mean nothing to the solver.
    wall.point_fields = {};
    wall.cell_fields = {};
    request.problem.excavations.push_back(std::move(wall));
  }
  if (request.problem.excavations.empty()) throw Error("the model has no excavations to analyse");
  const DocumentSettings& settings = document.settings();
  request.problem.material = {settings.material.E, settings.material.nu};
  request.problem.field_stress = document_field_stress(settings);
  request.solver_id = solver_id_or_default(settings.analysis.solver);
  request.solver_parameters = settings.analysis.parameters;
  request.criterion = settings.material.criterion;
  request.strength_method = settings.analysis.strength_factor;
  request.grids = document_grids(document);
  return request;
}

std::unique_ptr<MaterialStrength> document_strength(const PluginRegistry& registry,
                                                    const DocumentSettings& settings) {
  return configure_material_strength(registry, settings.material.criterion, settings.analysis.strength_factor);
}

EntityId store_results(Document& document, DatasetData results) {
  const EntityId existing = document.find_by_name(EntityKind::Dataset, kResultsDatasetName);
  if (existing != kNoEntity) {
    document.set_data(existing, std::move(results));
    return existing;
  }
  return document.add(kResultsDatasetName, std::move(results));
}

}  // namespace adit::core
