// A solved analysis kept next to its model, in MODEL.results/ (the model's
// file name with ".results"): the solver's own solution file (SDK 2.2
// StorableSolution), each grid with its stresses (core/io/grid_file.h), and
// kept.json, written last, which records when it was solved, the
// fingerprint of what it depends on (results_fingerprint.h), the far field
// the grids reflect and the size and SHA-1 of every file.
//
// Opening checks all of that against the request: kept results are used
// only when current; the solution then follows the request's far field by
// superposition, and a grid whose lattice or far field changed is evaluated
// again from the solution. Walls come from the solution, strength factors
// are computed again (criterion edits never make results stale).
//
//   KeptResults kept = open_kept_results(folder, registry, request, strength, progress);
//   if (kept.state != KeptResults::State::Current) { log(kept.message); ... solve ...;
//     keep_results(folder, registry, request, solved, results, progress); }
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/document/entity.h"
#include "core/plugins/plugin_registry.h"
#include "core/strength/material_strength.h"

#include <adit/progress.h>

#include <filesystem>
#include <string>
#include <vector>

namespace adit::core {

inline const char* const kKeptRecordName = "kept.json";

// False when the environment sets ADIT_KEPT_RESULTS=off (or 0): for model
// folders that are shared or read-only, and for test suites, which must not
// write beside the bundled examples nor race each other over their results.
bool kept_results_enabled();

// "<model file>.results" beside the model ("powerhouse.adit.results").
std::filesystem::path kept_results_folder(const std::filesystem::path& model_path);

struct KeptResults {
  enum class State {
    Current,  // used: solved and results below
    Missing,  // nothing kept (no folder or no kept.json)
    Stale,    // kept for other meshes, material, solver, parameters or plugin
    Refused,  // damaged, truncated or of another format
    NotKept,  // the solver cannot restore solutions (SDK 2.1 and older)
  };
  State state = State::Missing;
  // Current: "using results from DIR (solved DATE)"; else why they are not used.
  std::string message;
  std::vector<std::string> notes;  // grids evaluated again, and why
  SolvedAnalysis solved;           // Current only
  DatasetData results;             // Current only: walls and the request's grids
};

// Never throws for what is in the folder (that is Refused with a message);
// throws Cancelled, and adit::Error when the request's solver is not loaded.
KeptResults open_kept_results(const std::filesystem::path& folder, const PluginRegistry& registry,
                              const AnalysisRequest& request, const MaterialStrength* strength,
                              Progress& progress);

// Writes the kept results as a unit (core/io/result_set.h), replacing what
// was there. Returns "" when kept, else why not (a solver that cannot save).
// Throws adit::Error naming the folder or file when writing fails.
std::string keep_results(const std::filesystem::path& folder, const PluginRegistry& registry,
                         const AnalysisRequest& request, const SolvedAnalysis& solved,
                         const DatasetData& results, Progress& progress);

}  // namespace adit::core
