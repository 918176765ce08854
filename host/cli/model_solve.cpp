#include "model_solve.h"

#include "command.h"
#include "terminal_progress.h"

#include "core/mesh/model_excavations.h"
#include "core/model/field_stress.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_boundary.h"
#include "core/plugins/plugin_registry.h"

#include <adit/importer.h>
#include <adit/mesher.h>

#include <iostream>
#include <map>
#include <tuple>

namespace adit::cli {

namespace {

}  // namespace

void with_solved_model(const SolveRequest& request, const SolvedModelUse& use) {
  core::LoadOptions options;
  options.overrides = request.overrides;
  const core::Model model = core::load_model(request.model_path, options);
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const std::unique_ptr<MaterialStrength> strength =
      core::configure_material_strength(registry, model.material.criterion, model.analysis.strength_factor);
  const std::string solver_id =
      request.plugin ? *request.plugin : (model.analysis.solver.empty() ? std::string("bem-solver") : model.analysis.solver);
  const std::shared_ptr<Solver> solver = registry.create<Solver>(solver_id);
  ParamValues params = model.analysis.parameters;
  if (request.threads) {
    std::vector<ParamDesc> descs = core::call_plugin(solver_id, [&] { return solver->parameters(); });
    core::apply_assignment(descs, params, "threads=" + *request.threads);
  }
  TerminalProgress progress;
  SolveProblem problem;
  problem.excavations = core::model_excavation_surfaces(model, registry, progress);
  problem.material = {model.material.E, model.material.nu};
  problem.field_stress = core::to_field_stress(model.field_stress, model.axes);
  std::unique_ptr<Solution> solution =
      core::call_plugin(solver_id, [&] { return solver->solve(problem, params, progress); });
  try {
    core::call_plugin(solver_id, [&] { use(SolvedModel{model, *solution, strength.get()}, progress); });
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
}

int exit_code_of(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const core::InvalidModel& e) {
    for (const std::string& line : e.errors()) std::cerr << "adit " << command << ": " << line << "\n";
    return kExitInvalidInput;
  } catch (const core::UnreadableModel& e) {
    std::cerr << "adit " << command << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    std::cerr << "adit " << command << ": " << e.what() << "\n";
    return kExitInvalidInput;
  }
}

}  // namespace adit::cli
