#include "model_solve.h"

#include "command.h"
#include "terminal_progress.h"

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

// Joins the parts of one opening, merging vertices at identical positions
// (parts of a recipe share their boundary polylines exactly).
TriangleSurface weld(const std::string& name, const std::vector<TriangleSurface>& parts) {
  TriangleSurface out;
  out.name = name;
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  for (const TriangleSurface& part : parts) {
    std::vector<std::uint32_t> map(part.vertices.size());
    for (std::size_t v = 0; v < part.vertices.size(); ++v) {
      const Vec3 p = part.vertices[v];
      auto [it, added] = index.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(out.vertices.size()));
      if (added) out.vertices.push_back(p);
      map[v] = it->second;
    }
    for (const Triangle& t : part.triangles) out.triangles.push_back({map.at(t[0]), map.at(t[1]), map.at(t[2])});
  }
  return out;
}

std::vector<Polyline> recipe_inputs(const core::Model& model, const core::RecipePart& part, const std::string& where) {
  std::vector<Polyline> inputs;
  for (const core::PartInput& input : part.inputs) {
    if (input.polyline) {
      inputs.push_back(*input.polyline);
      continue;
    }
    bool found = false;
    for (const core::PolylineSetSpec& set : model.polyline_sets)
      if (set.name == input.polyline_set) {
        inputs.insert(inputs.end(), set.polylines.begin(), set.polylines.end());
        found = true;
      }
    if (!found) throw Error(where + ": no polyline set named '" + input.polyline_set + "'");
  }
  return inputs;
}

std::vector<TriangleSurface> excavation_surfaces(const core::Model& model, const core::PluginRegistry& registry,
                                                 Progress& progress) {
  std::vector<TriangleSurface> surfaces;
  for (std::size_t e = 0; e < model.excavations.size(); ++e) {
    const core::ExcavationSpec& spec = model.excavations[e];
    const std::string where = "excavations[" + std::to_string(e) + "] ('" + spec.name + "')";
    std::vector<TriangleSurface> parts;
    if (!spec.surface.empty()) {
      const std::string id = spec.importer.empty() ? registry.importer_for_file(spec.surface).id : spec.importer;
      const std::shared_ptr<Importer> importer = registry.create<Importer>(id);
      const ImportedData data = core::call_plugin(id, [&] { return importer->read(spec.surface, {}, progress); });
      parts = data.surfaces;
      if (parts.empty()) throw Error(where + ": " + spec.surface + " holds no triangle surface");
    } else {
      for (std::size_t p = 0; p < spec.recipe.size(); ++p) {
        const core::RecipePart& part = spec.recipe[p];
        const std::shared_ptr<Mesher> mesher = registry.create<Mesher>(part.plugin);
        const std::vector<Polyline> inputs = recipe_inputs(model, part, where + ".recipe[" + std::to_string(p) + "]");
        parts.push_back(core::call_plugin(part.plugin, [&] { return mesher->mesh(inputs, part.parameters, progress); }));
      }
    }
    if (parts.empty()) throw Error(where + ": neither a surface file nor a recipe");
    surfaces.push_back(weld(spec.name, parts));
  }
  if (surfaces.empty()) throw Error("the model has no excavations to analyse");
  return surfaces;
}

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
  problem.excavations = excavation_surfaces(model, registry, progress);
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
