// The stress analysis of a document, shared by the desktop program and
// `adit render`: the solve input from the document (assembled excavation
// meshes, material, far field), the solver plugin run through the registry,
// and its results as a dataset (wall surfaces with fields; the document's
// grids evaluated with a mask for points inside openings).
#pragma once

#include "core/document/document.h"
#include "core/plugins/plugin_registry.h"
#include "core/strength/material_strength.h"
#include "core/strength/strength_fields.h"

#include <adit/failure_criterion.h>
#include <adit/progress.h>
#include <adit/solver.h>

#include <memory>
#include <string>
#include <vector>

namespace adit::render {

// The name of the dataset an analysis writes into the document.
inline const char* const kResultsDatasetName = "results";

// A solution with the solver that made it: the solver object holds the
// plugin library loaded, so it must outlive the solution (member order).
struct SolvedAnalysis {
  std::string solver_id;
  std::shared_ptr<Solver> solver;
  std::unique_ptr<Solution> solution;
  FieldStress field_stress;  // what the solution currently reflects
};

// The document's far-field stress in the SDK's form (throws adit::Error
// naming the field_stress key when it is inconsistent).
FieldStress document_field_stress(const core::DocumentSettings& settings);

// Assembled excavation meshes, material and far field. Throws adit::Error
// naming the excavation when one has no assembled mesh, or when there is
// none at all.
SolveProblem solve_problem(const core::Document& document);

// The analysis' solver id: the document's, else "bem-solver".
std::string solver_id(const core::DocumentSettings& settings);

// Runs the solver; plugin exceptions come back as adit::Error, Cancelled
// passes through. Touches no document (safe on a worker thread).
SolvedAnalysis run_analysis(const core::PluginRegistry& registry, const core::DocumentSettings& settings,
                            const SolveProblem& problem, Progress& progress);

// The grids of the document (lattices without fields).
std::vector<Grid3D> document_grids(const core::Document& document);

// Wall results and the grids evaluated by the solution: stress, sigma1-3
// with directions and displacement; mask 1 (and fields 0) inside openings.
core::DatasetData results_dataset(const Solution& solution, std::vector<Grid3D> grids, Progress& progress);

using MaterialStrength = core::MaterialStrength;

// nullptr when the material has no criterion; throws adit::Error naming
// material.criterion and the criterion's own message for a bad parameter.
std::shared_ptr<const MaterialStrength> material_strength(const core::PluginRegistry& registry,
                                                          const core::DocumentSettings& settings);

// Adds "strength_factor" to every wall and grid of the results.
void add_strength_factor(core::DatasetData& results, const MaterialStrength& strength);

// Puts the dataset into the document under kResultsDatasetName, replacing an
// earlier one (not an undo step: results are derived, never saved).
core::EntityId store_results(core::Document& document, core::DatasetData results);

}  // namespace adit::render
