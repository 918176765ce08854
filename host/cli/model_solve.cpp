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

void MaterialStrength::add_to(TriangleSurface& wall) const {
  core::call_plugin(criterion, [&] { core::add_strength_factor(wall, *envelope, options); });
}

void MaterialStrength::add_to(Grid3D& grid) const {
  core::call_plugin(criterion, [&] { core::add_strength_factor(grid, *envelope, options); });
}

std::vector<double> MaterialStrength::factors(const FieldSet& fields, const std::string& owner) const {
  return core::call_plugin(criterion, [&] { return core::strength_factors(fields, *envelope, options, owner); });
}

namespace {

// The criterion by component id ("mohr-coulomb"), or by the id of a plugin
// with exactly one criterion ("adit.mohr-coulomb"): model files name either.
const core::ComponentEntry& find_criterion(const core::PluginRegistry& registry, const std::string& name) {
  const std::string where = "material.criterion.plugin";
  if (const core::ComponentEntry* e = registry.find(name); e && e->kind == Kind::FailureCriterion) return *e;
  const core::ComponentEntry* by_plugin = nullptr;
  std::string available;
  for (const core::ComponentEntry& e : registry.components()) {
    if (e.kind != Kind::FailureCriterion) continue;
    available += (available.empty() ? "" : ", ") + e.id;
    if (e.plugin_id != name) continue;
    if (by_plugin)
      throw Error(where + ": plugin '" + name + "' has several failure criteria; name one: " + by_plugin->id + ", " +
                  e.id);
    by_plugin = &e;
  }
  if (by_plugin) return *by_plugin;
  throw Error(where + ": no failure criterion '" + name + "'; available: " +
              (available.empty() ? std::string("none") : available));
}

// Configured before the solve, so a bad criterion parameter is reported at
// once rather than after minutes of solving.
std::unique_ptr<MaterialStrength> material_strength(const core::Model& model, const core::PluginRegistry& registry) {
  if (!model.material.criterion) return nullptr;
  const core::PluginChoice& choice = *model.material.criterion;
  const core::ComponentEntry& entry = find_criterion(registry, choice.plugin);
  auto strength = std::make_unique<MaterialStrength>();
  strength->criterion = entry.id;
  strength->plugin = entry.plugin_id;
  // Parameters the model leaves out take their described defaults, so
  // summary.json records every value used, whatever the criterion does.
  strength->parameters = core::default_values(entry.parameters);
  for (const auto& [name, value] : choice.parameters.all()) strength->parameters.set(name, value);
  strength->options.method =
      core::parse_strength_method(core::strength_factor_method_name(model.analysis.strength_factor));
  strength->component = registry.create<FailureCriterion>(entry.id);
  try {
    strength->envelope =
        core::call_plugin(entry.id, [&] { return strength->component->configure(strength->parameters); });
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    // The criterion's own message names the parameter; add where it came from.
    throw Error("material.criterion ('" + entry.id + "'): " + e.what());
  }
  if (!strength->envelope) throw Error("material.criterion: '" + entry.id + "' returned no envelope");
  return strength;
}

}  // namespace

void with_solved_model(const SolveRequest& request, const SolvedModelUse& use) {
  core::LoadOptions options;
  options.overrides = request.overrides;
  const core::Model model = core::load_model(request.model_path, options);
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  registry.rescan();
  const std::unique_ptr<MaterialStrength> strength = material_strength(model, registry);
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
