// The model-to-solution pipeline that `adit solve`, `adit probe` and
// `adit viz` share: load a model (with --set overrides), configure the
// material's failure criterion, build the excavation surfaces, solve, and
// hand the results to the command.
//
//   SolveRequest request{model_path, overrides, plugin, threads};
//   return exit_code_of("probe", [&] {
//     with_solved_model(request, [&](const SolvedModel& solved, Progress& progress) { ... });
//     return kExitOk;
//   });
#pragma once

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
};

// The failure criterion the model's material assigns, configured with the
// model's parameters (after --set), and the analysis' strength factor method.
// Every call into the criterion goes through the plugin boundary.
using MaterialStrength = core::MaterialStrength;

struct SolvedModel {
  const core::Model& model;
  const Solution& solution;
  const MaterialStrength* strength;  // nullptr when the material has no criterion
};

using SolvedModelUse = std::function<void(const SolvedModel&, Progress&)>;

// Loads, configures, meshes and solves the model, then calls `use` with the
// results. Model, criterion and solver errors are thrown as adit::Error
// (core::InvalidModel, core::UnreadableModel for the model file).
void with_solved_model(const SolveRequest& request, const SolvedModelUse& use);

// Runs `body`, turning model and solver errors into exit codes: 1 for an
// invalid model (including a criterion parameter out of range) or a model
// the solver cannot analyse, 2 for one that cannot be read. Usage errors and
// Cancelled pass through to main().
int exit_code_of(const std::string& command, const std::function<int()>& body);

}  // namespace adit::cli
