#include "core/analysis/analysis_pipeline.h"

#include "core/analysis/grid_evaluation.h"
#include "core/analysis/result_memory.h"
#include "meshcheck/solve_gate.h"

#include <adit/error.h>
#include <adit/machine_memory.h>

#include <chrono>

namespace adit::core {

std::string solver_id_or_default(const std::string& chosen) {
  return chosen.empty() ? std::string(kDefaultSolverId) : chosen;
}

std::vector<std::string> validate_problem(const AnalysisRequest& request, Progress& progress) {
  const SolveProblem& problem = request.problem;
  if (problem.excavations.empty()) throw Error("the model has no excavations to analyse");
  for (const TriangleSurface& excavation : problem.excavations)
    if (excavation.triangles.empty())
      throw Error("excavation '" + excavation.name + "' has no triangles to analyse");
  check_grid_memory(request.grids, adit::available_memory_bytes());
  progress.report(0.0, "checking the mesh");
  try {
    return refuse_defective_meshes(problem.excavations, progress);
  } catch (const DefectiveMesh& e) {
    if (!request.accept_defective_meshes) throw;
    std::vector<std::string> warnings;
    for (const std::string& line : e.lines()) warnings.push_back("solving a defective mesh as asked: " + line);
    return warnings;
  }
}

SolvedAnalysis solve_analysis(const PluginRegistry& registry, const AnalysisRequest& request, Progress& progress,
                              AnalysisTiming* timing) {
  auto timed = [&](const char* part, auto&& step) -> decltype(auto) {
    if (timing) return timing->time(part, step);
    return step();
  };
  std::vector<std::string> warnings = timed("mesh check", [&] { return validate_problem(request, progress); });
  SolvedAnalysis solved;
  solved.warnings = std::move(warnings);
  solved.solver_id = request.solver_id;
  timed("solve", [&] {
    const std::shared_ptr<Solver> solver = registry.create<Solver>(request.solver_id);
    solved.solution = solver->solve(request.problem, request.solver_parameters, progress);
  });
  solved.field_stress = request.problem.field_stress;
  return solved;
}

void set_field_stress(SolvedAnalysis& solved, const FieldStress& field) {
  solved.solution->set_field_stress(field);
  solved.field_stress = field;
}

std::unique_ptr<MaterialStrength> request_strength(const PluginRegistry& registry, const AnalysisRequest& request) {
  return configure_material_strength(registry, request.criterion, request.strength_method);
}

void add_strength_factor(DatasetData& results, const MaterialStrength& strength) {
  for (TriangleSurface& wall : results.surfaces) strength.add_to(wall);
  for (Grid3D& grid : results.grids) strength.add_to(grid);
}

DatasetData analysis_results(const Solution& solution, std::vector<Grid3D> grids, const MaterialStrength* strength,
                             Progress& progress, AnalysisTiming* timing) {
  auto timed = [&](const char* part, auto&& step) {
    if (timing) timing->time(part, step);
    else step();
  };
  DatasetData results;
  timed("wall stresses", [&] { results.surfaces = solution.wall_results(); });
  timed("grids", [&] {
    for (Grid3D& grid : grids) {
      progress.check();
      evaluate_grid(grid, solution, progress);
      results.grids.push_back(std::move(grid));
    }
  });
  if (strength) timed("strength factor", [&] { add_strength_factor(results, *strength); });
  return results;
}

AnalysisRun run_analysis(const PluginRegistry& registry, const AnalysisRequest& request,
                         const MaterialStrength* strength, Progress& progress, AnalysisTiming timing) {
  AnalysisRun run;
  run.timing = std::move(timing);
  run.solved = solve_analysis(registry, request, progress, &run.timing);
  const auto start = std::chrono::steady_clock::now();
  run.results = analysis_results(*run.solved.solution, request.grids, strength, progress, &run.timing);
  run.results_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace adit::core
