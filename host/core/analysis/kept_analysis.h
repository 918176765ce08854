// The analysis pipeline with kept results (kept_results.h): what
// `adit render`, `adit viz`, `adit probe` and `adit solve` run. Current
// kept results are used instead of a solve; stale, damaged or missing ones
// are solved again, and a solve is kept when asked.
//
//   KeptRunOptions kept{kept_results_folder(model_path)};
//   KeptAnalysisRun kept_run = run_or_reuse_analysis(registry, request, strength, progress, kept,
//   log);
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/kept_results.h"

#include <filesystem>
#include <functional>
#include <string>

namespace adit::core {

struct KeptRunOptions {
  std::filesystem::path folder;  // empty (or kept_results_enabled() false): no kept results at all
  bool reuse = true;             // false: solve whatever is kept (--no-cache)
  bool keep = true;              // keep what is solved here
};

using KeptLog = std::function<void(const std::string&)>;

struct KeptAnalysisRun {
  AnalysisRun run;
  bool reused = false;  // from kept results, without a solve
};

// Says on `log` which results are used, or why kept ones are not (stale:
// which inputs changed), and why a solve is not kept (a solver that cannot
// save, or a request that accepts defective meshes: those are never kept). A failure to write
// the kept results is logged, never thrown: the run's results stand.
KeptAnalysisRun run_or_reuse_analysis(const PluginRegistry& registry,
                                      const AnalysisRequest& request,
                                      const MaterialStrength* strength, Progress& progress,
                                      const KeptRunOptions& kept, const KeptLog& log,
                                      AnalysisTiming timing = {});

}  // namespace adit::core
