#include "render/analysis.h"

#include "core/model/field_stress.h"
#include "core/model/grid_lattice.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/scalars/principal_stress.h"

#include <adit/error.h>

namespace adit::render {
namespace {

// Grid fields from point results (compression positive): zero where masked.
void fill_grid(Grid3D& grid, const std::vector<PointResult>& results) {
  const std::size_t n = grid.point_count();
  if (results.size() != n)
    throw Error("solver returned " + std::to_string(results.size()) + " results for the " +
                std::to_string(n) + " points of grid '" + grid.name + "'");
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * n, 0.0)};
  Field disp{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * n, 0.0)};
  Field s[3] = {{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma2", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma3", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)}};
  Field dir[3] = {{"sigma1_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma2_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma3_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)}};
  grid.mask.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const PointResult& r = results[i];
    if (r.inside) {
      grid.mask[i] = 1;
      continue;
    }
    std::copy(r.stress.begin(), r.stress.end(), stress.values.begin() + 6 * i);
    disp.values[3 * i] = r.displacement.x;
    disp.values[3 * i + 1] = r.displacement.y;
    disp.values[3 * i + 2] = r.displacement.z;
    const core::PrincipalStresses p = core::principal_stresses(r.stress);
    for (int k = 0; k < 3; ++k) {
      s[k].values[i] = p.values[k];
      dir[k].values[3 * i] = p.axes[k].x;
      dir[k].values[3 * i + 1] = p.axes[k].y;
      dir[k].values[3 * i + 2] = p.axes[k].z;
    }
  }
  grid.fields.set(std::move(stress));
  grid.fields.set(std::move(disp));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(s[k]));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(dir[k]));
}

}  // namespace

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
    std::vector<Vec3> points;
    points.reserve(grid.point_count());
    for (int k = 0; k < grid.dims[2]; ++k)
      for (int j = 0; j < grid.dims[1]; ++j)
        for (int i = 0; i < grid.dims[0]; ++i) points.push_back(grid.point(i, j, k));
    fill_grid(grid, solution.evaluate(points, progress));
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
