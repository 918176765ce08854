// The one analysis pipeline of `adit solve`, `adit probe`, `adit render`,
// `adit viz` and the desktop program: a request (from a model,
// model_analysis.h, or from a document, document_analysis.h) -> check ->
// solve -> wall stresses -> grids -> strength factor.
//
//   AnalysisRequest request = model_analysis_request(model, registry, progress);
//   auto strength = request_strength(registry, request);       // bad parameters fail here
//   AnalysisRun run = run_analysis(registry, request, strength, progress);
//   // run.results: walls and grids with stresses (and strength_factor)
//
// Every step touches no document, so the desktop program runs it on its
// worker thread. Plugin objects are the registry's guarded proxies.
#pragma once

#include "core/analysis/analysis_timing.h"
#include "core/document/entity.h"
#include "core/model/model.h"
#include "core/plugins/plugin_registry.h"
#include "core/strength/material_strength.h"

#include <adit/grid.h>
#include <adit/progress.h>
#include <adit/solver.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace adit::core {

// The solver that runs when a model or document names none.
inline const char* const kDefaultSolverId = "adit.solver.bem";

// What an analysis needs, as plain data.
struct AnalysisRequest {
  SolveProblem problem;
  std::string solver_id = kDefaultSolverId;
  ParamValues solver_parameters;
  std::optional<PluginChoice> criterion;  // the material's failure criterion, if any
  StrengthFactorMethod strength_method = StrengthFactorMethod::StressRatio;
  std::vector<Grid3D> grids;  // lattices without fields, evaluated after the solve
  // Solve meshes the mesh check refuses (`--force`, or the desktop
  // program's confirmation); their defects then come back as warnings.
  bool accept_defective_meshes = false;
};

// The solver id a model or document chose, or kDefaultSolverId for "".
std::string solver_id_or_default(const std::string& chosen);

// The check every problem passes before any solver sees it, whichever front
// end asked (solve_analysis calls it first): at least one excavation, each
// with triangles, grids that fit in memory (result_memory.h: else
// NotEnoughMemory before anything is solved), and then the mesh check (meshcheck/solve_gate.h): a leaky,
// inside-out, self-intersecting or doubled mesh would solve to wrong
// stresses without a word, so it throws core::DefectiveMesh naming the
// defects, unless the request accepts them. Returns warnings (shape, or
// the defects accepted).
std::vector<std::string> validate_problem(const AnalysisRequest& request, Progress& progress);

// A solution with what it reflects. The solution is a guarded proxy
// (guarded_results.h) that holds its plugin library, so it may outlive the
// registry and the solver object.
struct SolvedAnalysis {
  std::string solver_id;
  std::vector<std::string> warnings;  // from validate_problem
  std::unique_ptr<Solution> solution;
  FieldStress field_stress;  // what the solution currently reflects
};

// validate_problem, then the solver. Plugin exceptions come back as
// adit::Error naming the solver; Cancelled passes through. With `timing`,
// the parts "mesh check" and "solve".
SolvedAnalysis solve_analysis(const PluginRegistry& registry, const AnalysisRequest& request, Progress& progress,
                              AnalysisTiming* timing = nullptr);

// Superposition: the solution follows a new far field without a new solve.
void set_field_stress(SolvedAnalysis& solved, const FieldStress& field);

// The request's failure criterion, configured; nullptr without one. Throws
// adit::Error naming material.criterion for a bad parameter.
std::unique_ptr<MaterialStrength> request_strength(const PluginRegistry& registry, const AnalysisRequest& request);

// Wall results and the grids evaluated by the solution (stress, sigma1-3
// with directions, displacement; mask 1 inside openings), with
// "strength_factor" on every wall and grid when `strength` is given. With
// `timing`, the parts "wall stresses", "grids" and "strength factor".
DatasetData analysis_results(const Solution& solution, std::vector<Grid3D> grids, const MaterialStrength* strength,
                             Progress& progress, AnalysisTiming* timing = nullptr);

// Adds (or replaces) "strength_factor" on every wall and grid of the results.
void add_strength_factor(DatasetData& results, const MaterialStrength& strength);

struct AnalysisRun {
  SolvedAnalysis solved;
  DatasetData results;
  double results_seconds = 0.0;  // walls, grids and strength factors, after the solve
  // The whole wait with its parts, from when `timing` started (the caller
  // may have timed loading the model before).
  AnalysisTiming timing;
};

// The whole pipeline: solve_analysis, then analysis_results of the
// request's grids, timed on `timing`.
AnalysisRun run_analysis(const PluginRegistry& registry, const AnalysisRequest& request,
                         const MaterialStrength* strength, Progress& progress, AnalysisTiming timing = {});

}  // namespace adit::core
