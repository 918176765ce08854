#include "gui/app.h"

#include "core/analysis/kept_results.h"
#include "core/document/commands.h"
#include "core/document/document_model.h"
#include "core/model/model_file.h"
#include "core/plugins/crash_report.h"
#include "gui/panels.h"
#include "gui/settings_paths.h"
#include "render/document_loading.h"
#include "render/shapes.h"

#include <adit/error.h>

#include <filesystem>
#include <map>

namespace adit::gui {
namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string absolute_path(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
  return error ? path : p.string();
}

}  // namespace

App::App(const AppOptions& options)
    : registry(core::PluginRegistry::standard_folders()),
      recent((std::filesystem::path(config_folder()) / "recent-files.txt").string()),
      recovery(state_folder(), options.autosave_interval),
      offer_recovery_(options.offer_recovery) {
  // Visual layers build off the GUI thread: a visualizer that hangs leaves
  // the window responsive (render/layer_build_job.h).
  layers.set_background(options.layers_in_background);
  layers.set_patience(options.layer_patience);
  rescan_plugins();
  document_token_ = document.subscribe([this](const core::DocumentChange& change) { on_document_change(change); });
  viewport.set_overlay([this](Viewport& v) { draw_modelling_overlay(*this, v); });
  mesh_check_token_ = document.subscribe([this](const core::DocumentChange& change) { on_mesh_check_change(change); });
  recovery_token_ = document.subscribe([this](const core::DocumentChange&) { ++document_edits_; });
  model_errors_token_ = document.subscribe(
      [this](const core::DocumentChange& change) { model_errors.on_change(change, document); });
  // A job that ignores Cancel is reported with the plugin call it is stuck in.
  worker.set_blame([] {
    char running[1024];
    return core::describe_running_plugin(running, sizeof running) ? std::string(running) : std::string();
  });
  if (options.demo_mesh) {
    // A sphere with a height field: shows lighting, bands and the colour bar
    // without any plugin or file.
    TriangleSurface sphere = render::uv_sphere({0, 0, 0}, 10.0, 32, 64);
    Field height{"height", FieldKind::Scalar, "m", {}};
    for (Vec3 v : sphere.vertices) height.values.push_back(v.z);
    sphere.point_fields.set(height);
    core::DatasetData dataset;
    dataset.surfaces.push_back(sphere);
    document.add("demo sphere", dataset);
    undo_stack.clear();
  }
  if (!options.model.empty()) {
    open(options.model);
  } else if (offer_recovery_) {
    offered_recovery = recovery.newest_left();
    if (offered_recovery) dialog = Dialog::RestoreRecovery;
  }
}

App::~App() {
  document.unsubscribe(document_token_);
  document.unsubscribe(mesh_check_token_);
  document.unsubscribe(recovery_token_);
  document.unsubscribe(model_errors_token_);
}

void App::rescan_plugins() {
  if (worker.busy() || layers.building()) {
    log.warning("plugins are rescanned when the current work has finished");
    return;
  }
  registry.rescan();
  int loaded = 0, refused = 0;
  for (const core::LibraryEntry& library : registry.libraries()) {
    if (library.loaded) {
      ++loaded;
    } else {
      ++refused;
      log.warning("plugin refused: " + library.path + ": " + library.reason);
    }
  }
  log.info("plugins: " + std::to_string(loaded) + " loaded, " + std::to_string(refused) + " refused");
}

void App::unless_unsaved(std::function<void()> action) {
  if (!dirty()) {
    action();
    return;
  }
  pending_action = std::move(action);
  dialog = Dialog::ConfirmDiscard;
}

void App::new_document() {
  forget_solution();
  document.clear();
  model_errors.clear();
  undo_stack.clear();
  path.clear();
  selected = core::kNoEntity;
  restored_unsaved_ = false;
  viewport.request_fit();
  log.info("new document");
}

void App::open(const std::string& model_path) {
  auto contents = std::make_shared<render::ModelContents>();
  auto kept = std::make_shared<core::KeptResults>();
  std::optional<RecoveredWork> restoring;
  if (offered_recovery && model_path == offered_recovery->model_path) restoring = offered_recovery;
  const bool started = worker.start(
      "Open " + file_name(model_path),
      [this, model_path, contents, kept](Progress& progress) {
        *contents = render::read_model(model_path, registry, progress, render::ModelErrors::List);
        *kept = read_kept_results(model_path, *contents, progress);
      },
      [this, model_path, contents, kept, restoring] {
        forget_solution();
        render::fill_document(*contents, document);
        modelling.forget_pending();  // its meshes were built by read_model
        undo_stack.clear();
        selected = core::kNoEntity;
        viewport.request_fit();
        for (const std::string& w : contents->warnings) log.warning(file_name(model_path) + ": " + w);
        model_errors.reset(contents->errors, document);
        report_model_errors(file_name(model_path));
        if (model_errors.empty()) adopt_kept_results(std::move(*kept));
        if (restoring) {
          path = restoring->source;
          restored_unsaved_ = true;
          remove_restored_work();  // an earlier restore in this session, now replaced
          restored_from_ = restoring;
          offered_recovery.reset();
          log.info("restored unsaved work" + (path.empty() ? std::string() : " of " + path));
        } else {
          path = absolute_path(model_path);
          restored_unsaved_ = false;
          recent.add(path);
          log.info("opened " + path);
          offer_recovery_for(path);
        }
      });
  if (!started) log.warning("busy: wait for '" + worker.label() + "' or cancel it");
}

void App::report_model_errors(const std::string& file) {
  show_model_errors = !model_errors.empty();
  if (model_errors.empty()) return;
  for (const ModelErrorList::Entry& entry : model_errors.entries()) log.error(file + ": " + entry.text);
  log.warning(file + " opened with " + std::to_string(model_errors.entries().size()) +
              " errors: their values show defaults; fix them or accept the values shown "
              "(Model errors window) before the analysis");
}

void App::save() {
  if (path.empty()) {
    dialog = Dialog::SaveAs;
    dialog_path = "model.adit";
    return;
  }
  save_as(path);
}

void App::save_as(const std::string& target) {
  std::string file = target;
  if (std::filesystem::path(file).extension().empty()) file += ".adit";
  try {
    core::save_model(core::model_from_document(document), file);
    mark_saved(absolute_path(file));
    log.info("saved " + path);
  } catch (const std::exception& e) {
    log.error("cannot save " + file + ": " + e.what());
  }
}

void App::mark_saved(const std::string& saved_path) {
  path = saved_path;
  undo_stack.set_clean();
  restored_unsaved_ = false;
  recovery.discard();
  remove_restored_work();
  recent.add(path);
}

void App::import(const std::string& file) {
  auto data = std::make_shared<ImportedData>();
  const bool started = worker.start(
      "Import " + file_name(file),
      [this, file, data](Progress& progress) { *data = render::import_file(registry, file, "", progress); },
      [this, file, data] {
        auto entities = render::entities_from_import(file, "", *data);
        if (entities.empty()) {
          log.warning(file_name(file) + " holds nothing Adit can use");
          return;
        }
        undo_stack.begin_macro("Import " + file_name(file));
        for (auto& [name, entity] : entities) {
          const core::EntityKind kind = core::kind_of(entity);
          undo_stack.push(std::make_unique<core::AddEntityCommand>(document.unique_name(kind, name), std::move(entity)));
        }
        undo_stack.end_macro();
        for (const std::string& w : data->warnings) log.warning(file_name(file) + ": " + w);
        viewport.request_fit();
        log.info("imported " + file);
      });
  if (!started) log.warning("busy: wait for '" + worker.label() + "' or cancel it");
}

void App::undo() {
  if (!undo_stack.can_undo()) return;
  log.info("undo " + undo_stack.undo_text());
  undo_stack.undo();
}

void App::redo() {
  if (!undo_stack.can_redo()) return;
  log.info("redo " + undo_stack.redo_text());
  undo_stack.redo();
}

void App::request_quit() {
  unless_unsaved([this] { quit_ = true; });
}

void App::tick() {
  worker.poll();
  const render::VisualLayerBuilder::News layer_news = layers.poll();
  if (layer_news.finished) viewport.scene_changed();
  for (const std::string& message : layer_news.not_responding) log.warning(message);
  // Every change is followed by plugin work (meshes, visual layers), which
  // could crash: the change reaches the recovery file before it runs.
  protect_unsaved_work();
  modelling.rebuild_meshes(worker);
  follow_field_stress();
  follow_criterion();
  seismic.frame(*this);
  autosave();
  if (pending_picture_ && !worker.busy() && !modelling.rebuild_pending() && !layers.building()) {
    viewport.request_picture(pending_picture_->path, pending_picture_->width, pending_picture_->height);
    pending_picture_.reset();
  }
}

void App::save_picture(const std::string& path, int width, int height) {
  pending_picture_ = PictureRequest{path, width, height};
}

void App::autosave() {
  // Restored work is copied into this session's own file at once, so its
  // old file can go without a moment where no copy exists.
  if (!dirty() || (!recovery.due() && !restored_from_)) return;
  write_recovery();
}

void App::protect_unsaved_work() {
  if (dirty() && document_edits_ != edits_in_recovery_) write_recovery();
}

void App::write_recovery() {
  edits_in_recovery_ = document_edits_;
  try {
    core::save_model(core::model_from_document(document), recovery.model_path());
    recovery.saved(path);
    remove_restored_work();
  } catch (const std::exception& e) {
    recovery.saved(path);  // try again after the interval, not every frame
    log.warning(std::string("autosave failed: ") + e.what());
  }
}

void App::shutdown() {
  worker.cancel();
  recovery.discard();
  remove_restored_work();  // the user chose to quit without saving it
}

void App::offer_recovery_for(const std::string& model_path) {
  if (!offer_recovery_ || dialog != Dialog::None) return;
  offered_recovery = recovery.left_for(model_path);
  if (offered_recovery) dialog = Dialog::RestoreRecovery;
}

void App::restore_offered_recovery() {
  if (offered_recovery) open(offered_recovery->model_path);
}

void App::decline_offered_recovery() {
  if (offered_recovery) Recovery::remove(*offered_recovery);
  offered_recovery.reset();
}

void App::remove_restored_work() {
  if (restored_from_) Recovery::remove(*restored_from_);
  restored_from_.reset();
}

std::string App::title() const {
  const std::string name = path.empty() ? "untitled" : file_name(path);
  return name + (dirty() ? "*" : "") + " - Adit";
}

}  // namespace adit::gui
