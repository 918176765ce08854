#include "model_solve.h"

#include "command.h"
#include "terminal_progress.h"

#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/kept_analysis.h"
#include "core/analysis/model_analysis.h"
#include "core/model/model_file.h"
#include "core/plugins/parameter_parsing.h"
#include "core/plugins/plugin_registry.h"

#include <iostream>

namespace adit::cli {

namespace {

// --threads N as the solver's own "threads" parameter, checked against its
// description.
void apply_threads(const core::PluginRegistry& registry, core::AnalysisRequest& request, const std::string& threads) {
  const core::ComponentEntry* entry = registry.find(request.solver_id);
  if (!entry || entry->kind != Kind::Solver) registry.create<Solver>(request.solver_id);  // throws, listing solvers
  core::apply_assignment(entry->parameters, request.solver_parameters, "threads=" + threads);
}

}  // namespace

void with_solved_model(const SolveRequest& request, const SolvedModelUse& use) {
  core::AnalysisTiming timing;  // the wait starts here: plugins, model, meshes
  core::PluginRegistry registry(core::PluginRegistry::standard_folders());
  timing.time("loading", [&] { registry.rescan(); });
  core::LoadOptions options;
  options.overrides = request.overrides;
  options.plugins = &registry.components();  // every plugin id and parameter checked before any run
  const core::Model model = timing.time("loading", [&] { return core::load_model(request.model_path, options); });
  TerminalProgress progress;
  try {
    core::AnalysisRequest analysis =
        timing.time("loading", [&] { return core::model_analysis_request(model, registry, progress); });
    if (request.plugin) analysis.solver_id = *request.plugin;
    if (request.threads) apply_threads(registry, analysis, *request.threads);
    if (!request.evaluate_grids) analysis.grids.clear();
    analysis.accept_defective_meshes = request.force;
    const std::unique_ptr<MaterialStrength> strength = core::request_strength(registry, analysis);
    core::KeptRunOptions kept{core::kept_results_folder(request.model_path), request.reuse_kept,
                              request.keep && request.overrides.empty() && request.evaluate_grids};
    const core::KeptLog log = [&](const std::string& line) {
      progress.finish();  // a line of its own, not into the progress bar
      std::cerr << "adit: " << line << "\n";
    };
    core::AnalysisRun run =
        core::run_or_reuse_analysis(registry, analysis, strength.get(), progress, kept, log, std::move(timing)).run;
    for (const std::string& warning : run.solved.warnings) std::cerr << "adit: warning: " << warning << "\n";
    const SolvedModel solved{model, *run.solved.solution, strength.get(), run.results, run.results_seconds, run.timing};
    if (request.work.empty()) use(solved, progress);
    else run.timing.time(request.work, [&] { use(solved, progress); });
    progress.finish();
    if (!run.timing.reported()) std::cout << "time: " << run.timing.summary().text() << "\n";
  } catch (...) {
    progress.finish();
    throw;
  }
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
  } catch (const NotEnoughMemory& e) {
    std::cerr << "adit " << command << ": not enough memory: " << e.what() << "\n";
    return kExitNotEnoughMemory;
  } catch (const Error& e) {
    std::cerr << "adit " << command << ": " << e.what() << "\n";
    return kExitInvalidInput;
  }
}

}  // namespace adit::cli
