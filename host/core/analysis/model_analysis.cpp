#include "core/analysis/model_analysis.h"

#include "core/mesh/model_excavations.h"
#include "core/model/field_stress.h"
#include "core/model/grid_lattice.h"

namespace adit::core {

AnalysisRequest model_analysis_request(const Model& model, const PluginRegistry& registry, Progress& progress) {
  AnalysisRequest request;
  request.problem.excavations = model_excavation_surfaces(model, registry, progress);
  request.problem.material = {model.material.E, model.material.nu};
  request.problem.field_stress = to_field_stress(model.field_stress, model.axes);
  request.solver_id = solver_id_or_default(model.analysis.solver);
  request.solver_parameters = model.analysis.parameters;
  request.criterion = model.material.criterion;
  request.strength_method = model.analysis.strength_factor;
  for (const GridSpec& spec : model.grids) request.grids.push_back(make_grid(spec));
  return request;
}

}  // namespace adit::core
