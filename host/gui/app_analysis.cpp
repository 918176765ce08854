// The App's analysis actions: solving on the worker, storing results as
// the "results" dataset, the first display, far-field superposition, and
// the results kept beside the model (opened with it, kept after a solve).
#include "gui/app.h"

#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/document_analysis.h"
#include "core/analysis/kept_results.h"
#include "core/document/commands.h"
#include "meshcheck/solve_gate.h"
#include "render/document_loading.h"

#include <adit/error.h>

#include <algorithm>
#include <filesystem>

namespace adit::gui {
namespace {

void drop_field(FieldSet& set, const std::string& name) {
  auto& f = set.fields;
  f.erase(std::remove_if(f.begin(), f.end(), [&](const Field& x) { return x.name == name; }), f.end());
}

// Keeps a finished analysis beside the model; what happened, for the log.
std::string keep_analysis(const std::filesystem::path& folder, const core::PluginRegistry& registry,
                          const core::AnalysisRequest& request, const core::AnalysisRun& run, Progress& progress) {
  if (request.accept_defective_meshes) return "results not kept: the meshes were solved despite the mesh check";
  try {
    const std::string why_not = core::keep_results(folder, registry, request, run.solved, run.results, progress);
    return why_not.empty() ? "results kept in " + folder.string() : "results not kept: " + why_not;
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    return std::string("results not kept: ") + e.what();
  }
}

bool same_field(const FieldStress& a, const FieldStress& b) {
  return a.stress == b.stress && a.gravitational == b.gravitational &&
         a.reference_elevation == b.reference_elevation && a.gradient == b.gradient;
}

}  // namespace

void App::on_document_change(const core::DocumentChange& change) {
  viewport.scene_changed();
  using Kind = core::DocumentChange::Kind;
  if (change.kind == Kind::SettingsChanged) {
    field_stress_pending_ = analysis_ != nullptr;
    return;
  }
  // Visual layers read datasets: rebuild them when one changes. Added and
  // changed entities can be looked at; removed ones are gone, so rebuild.
  const core::Entity* entity = document.find(change.id);
  if (change.kind == Kind::Removed || change.kind == Kind::Reset || change.kind == Kind::Renamed ||
      (entity && entity->kind() == core::EntityKind::Dataset))
    layers.inputs_changed();
}

void App::forget_solution() {
  // A running analysis job holds its own reference; its finish sees the
  // generation changed and drops the result.
  ++analysis_generation_;
  analysis_.reset();
  layers.set_solution(nullptr);
  field_stress_pending_ = false;
}

std::shared_ptr<const core::MaterialStrength> App::configured_strength() {
  const core::DocumentSettings& settings = document.settings();
  results_criterion_ = settings.material.criterion;
  results_method_ = settings.analysis.strength_factor;
  try {
    return core::document_strength(registry, settings);
  } catch (const std::exception& e) {
    log.error(std::string("no strength factor: ") + e.what());
    return nullptr;
  }
}

void App::follow_criterion() {
  const core::DocumentSettings& settings = document.settings();
  if (!analysis_ || worker.busy() || (settings.material.criterion == results_criterion_ &&
                     settings.analysis.strength_factor == results_method_))
    return;
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, core::kResultsDatasetName);
  if (id == core::kNoEntity) return;
  // Cheap next to a solve: done at once on this thread, from the stresses
  // already in the results.
  core::DatasetData results = std::get<core::DatasetData>(document.at(id).data);
  for (TriangleSurface& wall : results.surfaces) {
    drop_field(wall.point_fields, core::kStrengthFactorField);
    drop_field(wall.cell_fields, core::kStrengthFactorField);
  }
  for (Grid3D& grid : results.grids) drop_field(grid.fields, core::kStrengthFactorField);
  if (const auto strength = configured_strength()) {
    try {
      core::add_strength_factor(results, *strength);
    } catch (const std::exception& e) {
      log.error(std::string("no strength factor: ") + e.what());
    }
  }
  core::store_results(document, std::move(results));
}

void App::run_analysis(bool accept_defective_meshes) {
  if (worker.busy()) {
    log.warning("busy: wait for '" + worker.label() + "' or cancel it");
    return;
  }
  if (!model_errors.empty()) {
    log.error("analysis not run: the model opened with " + std::to_string(model_errors.entries().size()) +
              " errors, whose values show defaults; fix them or accept the values shown (Model errors window)");
    for (const ModelErrorList::Entry& entry : model_errors.entries()) log.error("  " + entry.text);
    show_model_errors = true;
    return;
  }
  core::AnalysisRequest request;
  try {
    request = core::document_analysis_request(document);
  } catch (const std::exception& e) {
    log.error(std::string("cannot run the analysis: ") + e.what());
    return;
  }
  request.accept_defective_meshes = accept_defective_meshes;
  auto run = std::make_shared<core::AnalysisRun>();
  auto refused = std::make_shared<std::vector<std::string>>();
  auto kept_note = std::make_shared<std::string>();
  const std::filesystem::path kept_folder =
      path.empty() || !core::kept_results_enabled() ? std::filesystem::path() : core::kept_results_folder(path);
  const int generation = analysis_generation_;
  // Configured before the solve, so a bad parameter shows at once.
  std::shared_ptr<const core::MaterialStrength> strength = configured_strength();
  worker.start(
      "Analysis",
      [this, run, refused, kept_note, kept_folder, strength, request = std::move(request)](Progress& progress) {
        try {
          *run = core::run_analysis(registry, request, strength.get(), progress);
          if (!kept_folder.empty()) *kept_note = keep_analysis(kept_folder, registry, request, *run, progress);
        } catch (const core::DefectiveMesh& e) {
          *refused = e.lines();
        }
      },
      [this, run, refused, kept_note, generation] {
        if (generation != analysis_generation_) return;  // the document was replaced meanwhile
        if (!refused->empty()) {
          refused_mesh_defects = *refused;
          log.error("analysis not run: the mesh is not fit to solve (Geometry > Check meshes shows where)");
          for (const std::string& line : refused_mesh_defects) log.error("  " + line);
          dialog = Dialog::ConfirmDefectiveSolve;
          return;
        }
        for (const std::string& warning : run->solved.warnings) log.warning(warning);
        analysis_ = std::make_shared<core::SolvedAnalysis>(std::move(run->solved));
        core::store_results(document, std::move(run->results));
        // Layers that can evaluate stresses at their own points use it.
        layers.set_solution(std::shared_ptr<const Solution>(analysis_, analysis_->solution.get()));
        const SolveStats stats = analysis_->solution->stats();
        // The whole wait, then its parts.
        log.info("analysis: " + std::to_string(stats.nodes) + " nodes, " + stats.method + ", " +
                 std::to_string(stats.iterations) + " iterations, " + run->timing.summary().text());
        if (!kept_note->empty()) log.info(*kept_note);
        if (document.ids(core::EntityKind::VisualLayer).empty() && registry.find("adit.visualizer.wall_contours"))
          add_visual_layer("adit.visualizer.wall_contours");
        // A far-field edit made while solving.
        field_stress_pending_ = true;
      });
}

core::KeptResults App::read_kept_results(const std::string& model_path, const render::ModelContents& contents,
                                         Progress& progress) const {
  core::KeptResults kept;
  if (!core::kept_results_enabled()) return kept;
  try {
    // The request as the analysis would make it, from a document of its own
    // (the job must not touch the App's).
    core::Document scratch;
    render::fill_document(contents, scratch);
    const core::AnalysisRequest request = core::document_analysis_request(scratch);
    const std::unique_ptr<core::MaterialStrength> strength = core::document_strength(registry, scratch.settings());
    return core::open_kept_results(core::kept_results_folder(model_path), registry, request, strength.get(),
                                   progress);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    // No kept results can match a model that cannot be analysed as it is.
    kept.message = e.what();
  }
  return kept;
}

void App::adopt_kept_results(core::KeptResults kept) {
  using State = core::KeptResults::State;
  if (kept.state == State::Missing || kept.state == State::NotKept) return;
  if (kept.state != State::Current) {
    log.warning(kept.message + " (not shown; Analysis > Run solves again)");
    return;
  }
  // As configured_strength() records for an analysis, without configuring again.
  results_criterion_ = document.settings().material.criterion;
  results_method_ = document.settings().analysis.strength_factor;
  analysis_ = std::make_shared<core::SolvedAnalysis>(std::move(kept.solved));
  core::store_results(document, std::move(kept.results));
  layers.set_solution(std::shared_ptr<const Solution>(analysis_, analysis_->solution.get()));
  log.info(kept.message);
  for (const std::string& note : kept.notes) log.info(note);
}

void App::clear_results() {
  forget_solution();
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, core::kResultsDatasetName);
  if (id != core::kNoEntity) document.remove(id);
}

void App::follow_field_stress() {
  if (!field_stress_pending_ || !analysis_ || worker.busy()) return;
  field_stress_pending_ = false;
  FieldStress field;
  try {
    field = core::document_field_stress(document.settings());
  } catch (const std::exception& e) {
    log.error(std::string("results not updated: ") + e.what());
    return;
  }
  if (same_field(field, analysis_->field_stress)) return;
  // The worker changes the solution's far field: no layer build may
  // evaluate it meanwhile. New ones build without it; those running finish
  // first (until then the update waits, retried every frame).
  layers.set_solution(nullptr);
  if (layers.solution_in_use(analysis_->solution.get())) {
    field_stress_pending_ = true;
    return;
  }
  auto analysis = analysis_;
  auto results = std::make_shared<core::DatasetData>();
  std::vector<Grid3D> grids = core::document_grids(document);
  std::shared_ptr<const core::MaterialStrength> strength = configured_strength();
  worker.start(
      "Update results",
      [analysis, results, field, strength, grids = std::move(grids)](Progress& progress) mutable {
        core::set_field_stress(*analysis, field);
        *results = core::analysis_results(*analysis->solution, std::move(grids), strength.get(), progress);
      },
      [this, analysis, results] {
        if (analysis != analysis_) return;  // a new solve or document since
        core::store_results(document, std::move(*results));
        layers.set_solution(std::shared_ptr<const Solution>(analysis_, analysis_->solution.get()));
        field_stress_pending_ = true;  // edits made meanwhile
      });
}

void App::abandon_layer_build(core::EntityId layer) {
  const std::string message = layers.abandon(layer);
  if (message.empty()) return;
  log.error(message);
  viewport.scene_changed();
}

void App::add_visual_layer(const std::string& plugin_id) { add_visual_layer(render::LayerSpec{plugin_id, {}}); }

void App::add_visual_layer(const render::LayerSpec& spec) {
  const std::string& plugin_id = spec.plugin;
  try {
    core::VisualLayerData data = render::layer_data(registry, spec);
    auto command = std::make_unique<core::AddEntityCommand>(
        document.unique_name(core::EntityKind::VisualLayer, plugin_id), std::move(data));
    core::AddEntityCommand* added = command.get();
    undo_stack.push(std::move(command));
    selected = added->id();
  } catch (const std::exception& e) {
    log.error("cannot add a " + plugin_id + " layer: " + e.what());
  }
}

}  // namespace adit::gui
