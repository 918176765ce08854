#include "core/analysis/kept_analysis.h"

#include <adit/error.h>

#include <chrono>

namespace adit::core {

KeptAnalysisRun run_or_reuse_analysis(const PluginRegistry& registry,
                                      const AnalysisRequest& request,
                                      const MaterialStrength* strength, Progress& progress,
                                      const KeptRunOptions& kept, const KeptLog& log,
                                      AnalysisTiming timing) {
  const bool enabled = !kept.folder.empty() && kept_results_enabled();
  if (enabled && kept.reuse) {
    const auto start = std::chrono::steady_clock::now();
    KeptResults found = timing.time("reading results", [&] {
      return open_kept_results(kept.folder, registry, request, strength, progress);
    });
    if (found.state == KeptResults::State::Current) {
      log(found.message);
      for (const std::string& note : found.notes) log(note);
      KeptAnalysisRun reused;
      reused.reused = true;
      reused.run.solved = std::move(found.solved);
      reused.run.results = std::move(found.results);
      reused.run.results_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      reused.run.timing = std::move(timing);
      return reused;
    }
    if (found.state != KeptResults::State::Missing) log(found.message + "; solving again");
  }
  KeptAnalysisRun solved;
  AnalysisRun& run = solved.run;
  run = run_analysis(registry, request, strength, progress, std::move(timing));
  // A solve of meshes the check refused is for studying the defect: it is
  // never kept, so no later run takes it for the model's results.
  if (enabled && kept.keep && request.accept_defective_meshes) {
    log("results not kept: the meshes were solved despite the mesh check (--force)");
  } else if (enabled && kept.keep) {
    try {
      const std::string why_not = run.timing.time("keeping results", [&] {
        return keep_results(kept.folder, registry, request, run.solved, run.results, progress);
      });
      if (!why_not.empty()) log("results not kept: " + why_not);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      log(std::string("results not kept: ") + e.what());
    }
  }
  return solved;
}

}  // namespace adit::core
