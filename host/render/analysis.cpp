#include "render/analysis.h"

#include "core/analysis/grid_evaluation.h"
#include "core/model/field_stress.h"
#include "core/model/grid_lattice.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/scalars/principal_stress.h"

#include <adit/error.h>

namespace adit::render {

FieldStress document_field_stress(const core::DocumentSettings& settings) {
  return core::to_field_stress(settings.field_stress, settings.axes);
}

SolveProblem solve_problem(const core::Document& document) {
  SolveProblem problem;
  for (core::EntityId id : document.ids(core::EntityKind::Excavation)) {
    const core::Entity& entity = document.at(id);
    const auto& excavation = std::get<core::ExcavationData>(entity.data);
    if (excavation.mesh.triangles.empty())
      throw Error("excavation '" + entity.name + "' has no assembled mesh to analyse");
    TriangleSurface wall = excavation.mesh;
    wall.name = entity.name;
    // Old results on the input mesh mean nothing to the solver.
    wall.point_fields = {};
    wall.cell_fields = {};
    problem.excavations.push_back(std::move(wall));
  }
  if (problem.excavations.empty()) throw Error("the model has no excavations to analyse");
  const core::DocumentSettings& settings = document.settings();
  problem.material = {settings.material.E, settings.material.nu};
  problem.field_stress = document_field_stress(settings);
  return problem;
}

std::string solver_id(const core::DocumentSettings& settings) {
  return settings.analysis.solver.empty() ? std::string("bem-solver") : settings.analysis.solver;
}

SolvedAnalysis run_analysis(const core::PluginRegistry& registry, const core::DocumentSettings& settings,
                            const SolveProblem& problem, Progress& progress) {
  SolvedAnalysis analysis;
  analysis.solver_id = solver_id(settings);
  analysis.solver = registry.create<Solver>(analysis.solver_id);
  const ParamValues& params = settings.analysis.parameters;
  analysis.solution = core::call_plugin(
      analysis.solver_id, [&] { return analysis.solver->solve(problem, params, progress); });
  if (!analysis.solution) throw Error("solver '" + analysis.solver_id + "' returned no solution");
  analysis.field_stress = problem.field_stress;
  return analysis;
}

std::vector<Grid3D> document_grids(const core::Document& document) {
  std::vector<Grid3D> grids;
  for (core::EntityId id : document.ids(core::EntityKind::Grid)) {
    const core::Entity& entity = document.at(id);
    Grid3D grid = core::make_grid(std::get<core::GridData>(entity.data).spec);
    grid.name = entity.name;
    grids.push_back(std::move(grid));
  }
  return grids;
}

core::DatasetData results_dataset(const Solution& solution, std::vector<Grid3D> grids, Progress& progress) {
  core::DatasetData results;
  results.surfaces = solution.wall_results();
  for (Grid3D& grid : grids) {
    progress.check();
    core::evaluate_grid(grid, solution, progress);
    results.grids.push_back(std::move(grid));
  }
  return results;
}

std::shared_ptr<const MaterialStrength> material_strength(const core::PluginRegistry& registry,
                                                          const core::DocumentSettings& settings) {
  return core::configure_material_strength(registry, settings.material.criterion,
                                           settings.analysis.strength_factor);
}

void add_strength_factor(core::DatasetData& results, const MaterialStrength& strength) {
  core::call_plugin(strength.criterion, [&] {
    for (TriangleSurface& wall : results.surfaces) core::add_strength_factor(wall, *strength.envelope, strength.options);
    for (Grid3D& grid : results.grids) core::add_strength_factor(grid, *strength.envelope, strength.options);
  });
}

core::EntityId store_results(core::Document& document, core::DatasetData results) {
  const core::EntityId existing = document.find_by_name(core::EntityKind::Dataset, kResultsDatasetName);
  if (existing != core::kNoEntity) {
    document.set_data(existing, std::move(results));
    return existing;
  }
  return document.add(kResultsDatasetName, std::move(results));
}

}  // namespace adit::render
