// The desktop program's state and the actions its menus, shortcuts and
// panels call: one owned Document with its UndoStack, the plugin registry,
// the log, the background worker, recent files and crash recovery. The
// ImGui drawing lives in the panel files (panels.h); this file has no ImGui.
#pragma once

#include "core/analysis/analysis_pipeline.h"
#include "core/document/document.h"
#include "core/document/undo_stack.h"
#include "core/plugins/plugin_registry.h"
#include "gui/interpolate_form.h"
#include "gui/line_query.h"
#include "gui/log.h"
#include "gui/modelling.h"
#include "gui/mesh_check_state.h"
#include "gui/model_errors.h"
#include "gui/recent_files.h"
#include "gui/recovery.h"
#include "gui/seismic_state.h"
#include "gui/viewport.h"
#include "gui/worker.h"
#include "render/visual_layers.h"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace adit::core {
struct KeptResults;
}
namespace adit::render {
struct ModelContents;
}

namespace adit::gui {

struct AppOptions {
  std::string model;       // open at start ("" = empty document)
  bool demo_mesh = false;  // add a built-in test surface (hidden flag, tests)
  // Offer work an earlier session left unsaved (false for unattended runs,
  // which also never remove it).
  bool offer_recovery = true;
  std::chrono::seconds autosave_interval = std::chrono::minutes(3);
  // How long a picture waits for a visual layer whose build shows no
  // progress before it is drawn without that layer.
  std::chrono::seconds layer_patience = std::chrono::minutes(1);
  // Visual layers build on threads of their own, so a visualizer that hangs
  // leaves the window responsive; false builds them when the scene is
  // (window-free tests that read the scene at once).
  bool layers_in_background = true;
};

// Which modal popup is open (ImGui path-entry dialogs and questions).
enum class Dialog {
  None, Open, SaveAs, Import, SavePicture, ExportResults, ConfirmDiscard, RestoreRecovery, ConfirmDefectiveSolve, About
};

class App {
 public:
  explicit App(const AppOptions& options);
  ~App();

  // ---- actions (menus, shortcuts)
  void new_document();
  void open(const std::string& path);  // on the worker; replaces the document
  void save();                         // asks for a path when there is none
  void save_as(const std::string& path);
  void import(const std::string& path);  // on the worker; one undo step
  // View > Save picture: written once the worker is idle and no mesh is
  // waiting to be rebuilt, so the picture shows the document as it is.
  void save_picture(const std::string& path, int width = 0, int height = 0);
  bool picture_pending() const { return pending_picture_.has_value() || viewport.picture_pending(); }
  void undo();
  void redo();
  void request_quit();
  void rescan_plugins();
  // Analysis (app_analysis.cpp): solves on the worker, then the results
  // replace the "results" dataset and wall contours of sigma1 become the
  // first display. A far-field edit afterwards updates the results by
  // superposition (Solution::set_field_stress), without a new solve.
  // A mesh the check refuses is not solved: its defects go to
  // refused_mesh_defects and the ConfirmDefectiveSolve popup, whose "Solve
  // anyway" runs again with accept_defective_meshes.
  void run_analysis(bool accept_defective_meshes = false);
  std::vector<std::string> refused_mesh_defects;
  // Errors the model opened with (model_errors.h); the analysis waits until
  // each is fixed or its shown value accepted (the Model errors window).
  ModelErrorList model_errors;
  bool show_model_errors = false;
  void clear_results();
  bool has_solution() const { return analysis_ != nullptr; }
  // Analysis > Line query (app_line_query.cpp, line_query_window.cpp):
  // evaluates the solution at line_query's points on the worker; the result
  // lands in line_query.result, then `done` runs (on the GUI thread). Errors
  // go to the log. False (nothing started) without a solution or while busy.
  LineQueryState line_query;
  bool run_line_query(std::function<void()> done = {});
  // The last line query as CSV (every field) or as a PNG graph of one
  // field; throw adit::Error naming the file.
  void write_line_query_csv(const std::string& csv_path) const;
  void write_line_query_png(const std::string& png_path, const std::string& field) const;
  // File > Export results: the "results" dataset as walls.vtu and NAME.vti
  // per grid (core::ResultSet, so a failure leaves the folder as it was),
  // and picked.csv with the picked point's values when there is a pick.
  // Throws adit::Error without results or when a file cannot be written.
  void export_results(const std::string& folder);
  // Analysis > Interpolate (interpolate_form.h): scattered samples onto a
  // grid dataset with an interpolator plugin, on the worker.
  InterpolateForm interpolate;
  // Adds a visual layer of that visualizer with its default parameters (one
  // undo step) and selects it.
  void add_visual_layer(const std::string& plugin_id);
  // With parameters ("adit.visualizer.cutting_plane:orientation=plan,positions=-20"); one
  // undo step; a bad spec or value goes to the log.
  void add_visual_layer(const render::LayerSpec& spec);
  // Gives up on the layer's build that does not return: the layer shows as
  // failed, the rest of the document is untouched (the Visuals panel's
  // Abandon button).
  void abandon_layer_build(core::EntityId layer);
  // Mesh checks (app_mesh_check.cpp): Geometry > Check meshes runs the
  // checks on the worker over every excavation mesh; the panel lists the
  // rows; selecting one frames and highlights it. Results go stale when an
  // excavation changes. Reorient normals is one undo step (a surface file's
  // fix is written beside it and read from there); returns the flips.
  void run_mesh_check();
  void select_defect(std::size_t row);
  void clear_mesh_check();
  std::size_t reorient_normals();
  MeshCheckState mesh_check;
  // Runs `action` now when there is nothing unsaved, otherwise after the
  // user chose Save or Discard in the confirmation popup.
  void unless_unsaved(std::function<void()> action);

  // ---- per frame
  void tick();  // worker completion, autosave, recovery before plugin work
  bool dirty() const { return undo_stack.dirty() || restored_unsaved_; }
  std::string title() const;  // "sphere.adit* - Adit"
  bool quit_requested() const { return quit_; }
  // After a clean exit: no recovery prompt next time.
  void shutdown();

  // ---- state the panels read and edit
  core::Document document;
  core::UndoStack undo_stack{document};
  core::PluginRegistry registry;
  Log log;
  Worker worker{log};
  RecentFiles recent;
  Recovery recovery;
  render::VisualLayerBuilder layers{registry};
  Viewport viewport;
  // Event catalogues: time window, playback, density layers (seismic_state.h).
  SeismicState seismic;
  // Geometry menu tools and the recipe follower (modelling.h).
  Modelling modelling{document, undo_stack, registry, log};
  std::string path;  // "" for a new, unsaved document
  core::EntityId selected = core::kNoEntity;

  Dialog dialog = Dialog::None;
  std::string dialog_path;  // the text in the path-entry popup
  int picture_width = 0, picture_height = 0;  // Save picture: 0 = the viewport's size
  std::optional<Vec3> envelope_pick;  // the pick the failure-envelope window last opened for
  std::function<void()> pending_action;  // after ConfirmDiscard
  // What the RestoreRecovery popup offers: work an earlier session left
  // unsaved, for the model just opened or (at a plain start) the newest.
  std::optional<RecoveredWork> offered_recovery;
  void restore_offered_recovery();  // opens it; removed once it is safe again
  void decline_offered_recovery();  // removes it

 private:
  std::optional<PictureRequest> pending_picture_;
  void autosave();
  // Plugin code about to run (a mesher, a visualizer, the analysis) could
  // crash the program: unsaved edits go to the recovery file first.
  void protect_unsaved_work();
  void write_recovery();
  int recovery_token_ = 0;
  long document_edits_ = 0, edits_in_recovery_ = 0;
  void on_document_change(const core::DocumentChange& change);
  void follow_field_stress();  // per frame: superpose a changed far field
  void forget_solution();
  // Kept results (core/analysis/kept_results.h, app_analysis.cpp): read
  // with the model on the worker, shown once it is open when current,
  // reported when stale or damaged; an analysis keeps its results.
  core::KeptResults read_kept_results(const std::string& model_path, const render::ModelContents& contents,
                                      Progress& progress) const;
  void adopt_kept_results(core::KeptResults kept);
  void report_model_errors(const std::string& file);  // to the log, and opens the window
  // The material's criterion configured, or nullptr when it has none or it
  // cannot be configured (the reason goes to the log: stresses still show).
  std::shared_ptr<const core::MaterialStrength> configured_strength();
  // Per frame: strength factors of the stored results follow criterion edits.
  void follow_criterion();
  // Kept out of every undo command: it is a plugin object, only the worker
  // touches it while a job runs.
  std::shared_ptr<core::SolvedAnalysis> analysis_;
  bool field_stress_pending_ = false;
  // The criterion and method the stored results' strength factors reflect.
  std::optional<core::PluginChoice> results_criterion_;
  core::StrengthFactorMethod results_method_ = core::StrengthFactorMethod::StressRatio;
  int analysis_generation_ = 0;
  void mark_saved(const std::string& saved_path);
  void on_mesh_check_change(const core::DocumentChange& change);
  void show_mesh_check_highlights();
  int mesh_check_token_ = 0;
  int model_errors_token_ = 0;
  int mesh_check_edits_ = 0, mesh_check_resets_ = 0;
  bool quit_ = false;
  bool restored_unsaved_ = false;
  bool offer_recovery_ = true;
  // Restored work whose files go once this session's autosave or a save
  // holds it (or the user quits without saving it).
  std::optional<RecoveredWork> restored_from_;
  void offer_recovery_for(const std::string& model_path);
  void remove_restored_work();
  int document_token_ = 0;
};

}  // namespace adit::gui
