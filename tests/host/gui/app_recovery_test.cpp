// Crash recovery as the user meets it (issue: a crash, then `adit-gui MODEL`
// showed no offer, and a clean quit or a --screenshot run deleted the work).
// A session that dies leaves its autosave; opening that model offers it;
// unattended runs and other sessions never remove it; restoring keeps a
// copy at every moment; declining removes it.
#include "gui/app.h"
#include "app_test_home.h"

#include "core/document/commands.h"
#include "core/model/model_file.h"
#include "gui/settings_paths.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

// A home of its own per test case: CTest runs the cases in parallel.
fs::path fresh_home(const char* name) { return test::fresh_app_home(name); }

core::PolylineSetData contour(double size) {
  Polyline p;
  p.name = "contour";
  p.points = {{0, 0, 0}, {size, 0, 0}, {size, size, 0}, {0, size, 0}};
  p.closed = true;
  return core::PolylineSetData{{p}};
}

AppOptions options(bool offer, const std::string& model = "") {
  AppOptions o;
  o.offer_recovery = offer;
  o.model = model;
  o.autosave_interval = std::chrono::seconds(0);  // autosave on every tick with changes
  return o;
}

// A session that saves `model` with one polyline set, adds a second, is
// autosaved, and then dies (its App is destroyed without shutdown()).
void crash_with_unsaved_work(const fs::path& model) {
  App app(options(false));
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", contour(10)));
  app.save_as(model.string());
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("stope", contour(20)));
  app.tick();
  REQUIRE(fs::exists(app.recovery.model_path()));
}

// Autosaved models in the state folder (which is also where the tests keep
// their models: ADIT_GUI_HOME stands for both folders).
std::size_t recovery_files() {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(state_folder()))
    count += entry.path().extension() == ".adit" && entry.path().filename().string().rfind("recovery", 0) == 0;
  return count;
}

}  // namespace

TEST_CASE("opening a model whose work was left unsaved offers it", "[gui][app][recovery]") {
  const fs::path model = fresh_home("gui_recovery_offer") / "mine.adit";
  crash_with_unsaved_work(model);

  App app(options(true, model.string()));
  app.worker.wait();
  CHECK(app.document.size() == 1);  // the saved model is open...
  REQUIRE(app.dialog == Dialog::RestoreRecovery);  // ...and the unsaved work is offered
  REQUIRE(app.offered_recovery);
  CHECK(fs::weakly_canonical(app.offered_recovery->source) == fs::weakly_canonical(model));

  app.restore_offered_recovery();
  app.worker.wait();
  CHECK(app.document.size() == 2);
  CHECK(app.dirty());
  CHECK(fs::weakly_canonical(app.path) == fs::weakly_canonical(model));
  CHECK(recovery_files() == 1);  // the dead session's file: no copy of our own yet
  app.tick();                    // our own copy is written at once, then the old file goes
  CHECK(recovery_files() == 1);
  CHECK(fs::exists(app.recovery.model_path()));

  app.save();
  CHECK(recovery_files() == 0);
  app.shutdown();
}

TEST_CASE("a plain start offers the newest work left behind", "[gui][app][recovery]") {
  const fs::path model = fresh_home("gui_recovery_plain") / "mine.adit";
  crash_with_unsaved_work(model);
  App app(options(true));
  REQUIRE(app.dialog == Dialog::RestoreRecovery);
  REQUIRE(app.offered_recovery);
  app.decline_offered_recovery();
  CHECK_FALSE(app.offered_recovery);
  CHECK(recovery_files() == 0);
  app.shutdown();
}

TEST_CASE("unattended runs and clean quits of other sessions keep left work", "[gui][app][recovery]") {
  const fs::path model = fresh_home("gui_recovery_unattended") / "mine.adit";
  crash_with_unsaved_work(model);
  {
    // What `adit-gui --screenshot MODEL` does: no offer, and it edits nothing.
    App unattended(options(false, model.string()));
    unattended.worker.wait();
    CHECK(unattended.dialog == Dialog::None);
    unattended.shutdown();
  }
  {
    // Another session with unsaved edits of its own that quits cleanly.
    App other(options(false));
    other.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", contour(5)));
    other.tick();
    CHECK(recovery_files() == 2);
    other.shutdown();
  }
  CHECK(recovery_files() == 1);
  App later(options(true, model.string()));
  later.worker.wait();
  CHECK(later.dialog == Dialog::RestoreRecovery);
  later.shutdown();
}

TEST_CASE("work left for another model is not offered when this one opens", "[gui][app][recovery]") {
  const fs::path home = fresh_home("gui_recovery_other");
  crash_with_unsaved_work(home / "mine.adit");
  {
    App writer(options(false));
    writer.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", contour(3)));
    writer.save_as((home / "other.adit").string());
    writer.shutdown();
  }
  App app(options(true, (home / "other.adit").string()));
  app.worker.wait();
  CHECK(app.dialog == Dialog::None);
  CHECK_FALSE(app.offered_recovery);
  app.shutdown();
  CHECK(recovery_files() == 1);
}

TEST_CASE("an edit reaches the recovery file before the plugin work it causes, whatever the interval",
          "[gui][app][recovery]") {
  fresh_home("app_recovery_before_plugin_work");
  AppOptions slow = options(false);
  slow.autosave_interval = std::chrono::hours(1);  // the autosave alone would not write for an hour
  App app(slow);
  app.tick();
  CHECK_FALSE(fs::exists(app.recovery.model_path()));  // nothing unsaved yet
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", contour(10)));
  app.tick();  // meshes and visual layers (plugin code) are rebuilt after this
  REQUIRE(fs::exists(app.recovery.model_path()));
  CHECK(core::load_model(app.recovery.model_path()).polyline_sets.size() == 1);
  const auto written = fs::last_write_time(app.recovery.model_path());
  app.tick();  // no new edit: not written again
  CHECK(fs::last_write_time(app.recovery.model_path()) == written);
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("stope", contour(20)));
  app.tick();
  CHECK(core::load_model(app.recovery.model_path()).polyline_sets.size() == 2);
}
