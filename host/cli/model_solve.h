// How `adit solve`, `adit probe` and `adit viz` run a model: load it (with
// --set overrides), apply --plugin and --threads, run the analysis pipeline
// (core/analysis/analysis_pipeline.h) with terminal progress, and hand the
// results to the command.
//
//   SolveRequest request{model_path, overrides, plugin, threads};
//   return exit_code_of("probe", [&] {
//     with_solved_model(request, [&](const SolvedModel& solved, Progress& progress) { ... });
//     return kExitOk;
//   });
#pragma once

#include "core/analysis/analysis_timing.h"
#include "core/document/entity.h"
#include "core/model/model.h"
#include "core/strength/material_strength.h"
#include "core/strength/strength_fields.h"

#include <adit/failure_criterion.h>
#include <adit/fields.h>
#include <adit/geometry.h>
#include <adit/grid.h>
#include <adit/progress.h>
#include <adit/solver.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace adit::cli {

// What a command needs to run a model.
struct SolveRequest {
  std::string model_path;
  std::vector<std::string> overrides;  // --set key=value
  std::optional<std::string> plugin;   // --plugin ID (solver component)
  std::optional<std::string> threads;  // --threads N
  bool evaluate_grids = true;          // false: walls only (probe evaluates its own points)
  bool force = false;                  // --force: solve a mesh the mesh check refuses
  // Kept results (core/analysis/kept_results.h, MODEL.results/ beside the
  // model): used when current unless reuse_kept is false (--no-cache), and
  // what is solved is kept, when there are no --set overrides and the
  // model's grids were evaluated (so the kept set is the model's whole).
  bool reuse_kept = true;
  bool keep = true;
  // The part of the wait the command's own work is reported as ("probing");
  // empty: "other", or the parts the command times itself.
  std::string work;
};

// The failure criterion the model's material assigns, configured with the
// model's parameters (after --set), and the analysis' strength factor method.
// Every call into the criterion goes through the plugin boundary.
using MaterialStrength = core::MaterialStrength;

struct SolvedModel {
  const core::Model& model;
  const Solution& solution;          // a guarded proxy of the solver's solution
  const MaterialStrength* strength;  // nullptr when the material has no criterion
  // Walls and the model's grids with stresses (and strength_factor).
  const core::DatasetData& results;
  double results_seconds;            // time to evaluate them after the solve
  // The whole wait since the command started, with its parts; a command
  // that reports it itself (adit solve, with what it wrote) marks it so.
  core::AnalysisTiming& timing;
};

using SolvedModelUse = std::function<void(const SolvedModel&, Progress&)>;

// Loads, configures, meshes and solves the model (or reads its kept
// results, saying so on stderr: "adit: using results from ..."), then calls `use` with the
// results, then prints the whole wait with its parts ("time: 4.52 s in all:
// loading 0.31 s, mesh check 0.02 s, solve 2.10 s, ...") unless `use`
// reported it. Model, criterion and solver errors are thrown as adit::Error
// (core::InvalidModel, core::UnreadableModel for the model file).
void with_solved_model(const SolveRequest& request, const SolvedModelUse& use);

// Runs `body`, turning model and solver errors into exit codes: 1 for an
// invalid model (including a criterion parameter out of range) or a model
// the solver cannot analyse, 2 for one that cannot be read. Usage errors and
// Cancelled pass through to main().
int exit_code_of(const std::string& command, const std::function<int()>& body);

}  // namespace adit::cli
