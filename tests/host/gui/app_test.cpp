// The App's actions without a window (only Viewport::draw needs OpenGL):
// dirty flag and title star, save / open round trip, undo, asking before
// discarding unsaved changes.
#include "gui/app.h"

#include "core/document/commands.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

// Each test case its own home: CTest runs them in parallel.
fs::path fresh_home(const char* name) {
  const fs::path home = fs::path(ADIT_BINARY_DIR) / "tests" / name;
  fs::remove_all(home);
  fs::create_directories(home);
  setenv("ADIT_GUI_HOME", home.c_str(), 1);  // recent files and recovery stay here
  return home;
}

core::PolylineSetData square() {
  Polyline p;
  p.name = "contour";
  p.points = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  p.closed = true;
  return core::PolylineSetData{{p}};
}

}  // namespace

TEST_CASE("edits mark the document dirty, save makes it clean, open reads it back", "[gui][app]") {
  const fs::path home = fresh_home("gui_app_dirty_save_open");
  AppOptions options;
  options.offer_recovery = false;
  App app(options);
  CHECK(app.title() == "untitled - Adit");
  CHECK_FALSE(app.dirty());

  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", square()));
  CHECK(app.dirty());
  CHECK(app.title() == "untitled* - Adit");

  const fs::path file = home / "drift.adit";
  app.save_as((home / "drift").string());  // the extension is added
  REQUIRE(fs::exists(file));
  CHECK_FALSE(app.dirty());
  CHECK(app.title() == "drift.adit - Adit");
  CHECK(app.recent.paths().front() == fs::weakly_canonical(file).string());

  app.undo();
  CHECK(app.document.size() == 0);
  CHECK(app.dirty());
  app.redo();
  CHECK_FALSE(app.dirty());  // back at the saved step

  // Quitting with unsaved changes asks first; Discard would run the action.
  app.undo();
  app.request_quit();
  CHECK_FALSE(app.quit_requested());
  CHECK(app.dialog == Dialog::ConfirmDiscard);
  REQUIRE(app.pending_action);

  // Open replaces the document (on the worker) and is clean again.
  app.dialog = Dialog::None;
  app.pending_action = nullptr;
  app.open(file.string());
  app.worker.wait();
  REQUIRE(app.document.size() == 1);
  const core::Entity& entity = app.document.at(app.document.ids().front());
  CHECK(entity.name == "drift");
  REQUIRE(std::get_if<core::PolylineSetData>(&entity.data));
  CHECK(std::get<core::PolylineSetData>(entity.data).polylines.at(0).points.size() == 4);
  CHECK_FALSE(app.dirty());
  CHECK_FALSE(app.undo_stack.can_undo());
  app.request_quit();
  CHECK(app.quit_requested());
}

TEST_CASE("opening a missing file logs an error and keeps the document", "[gui][app]") {
  fresh_home("gui_app_missing_file");
  AppOptions options;
  options.offer_recovery = false;
  App app(options);
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("drift", square()));
  app.open("/no/such/model.adit");
  app.worker.wait();
  CHECK(app.document.size() == 1);
  bool logged = false;
  for (const LogLine& line : app.log.lines())
    logged |= line.level == LogLevel::Error && line.text.find("model.adit") != std::string::npos;
  CHECK(logged);
}
