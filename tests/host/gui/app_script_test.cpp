// A script run a line at a time (gui/script_runner.h) in the App (no
// window): `analyse` waits for the results, `set` changes the material or
// far field as one undo step through the model file's own checks, layers are
// shown, hidden, changed and removed by name, `save` writes the model, and
// the first failing line stops the script naming FILE:LINE.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/script.h"
#include "gui/script_runner.h"

#include "core/model/model_file.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

// The frame loop without a window: tick, then the runner, until it is done.
void run_to_end(App& app, ScriptRunner& script) {
  for (int frame = 0; frame < 1000 && !script.finished(); ++frame) {
    app.worker.wait();
    app.tick();
    script.step(app);
  }
  app.worker.wait();
  app.tick();
}

fs::path write_script(const fs::path& home, const std::string& text) {
  const fs::path path = home / "test.script";
  std::ofstream(path) << text;
  return path;
}

bool logged_error_containing(const App& app, const std::string& text) {
  for (const LogLine& line : app.log.lines())
    if (line.level == LogLevel::Error && line.text.find(text) != std::string::npos) return true;
  return false;
}

core::EntityId layer_named(const App& app, const std::string& name) {
  return app.document.find_by_name(core::EntityKind::VisualLayer, name);
}

}  // namespace

TEST_CASE("a script analyses, sets model values, drives layers and saves, waiting for each step",
          "[gui][script]") {
  const fs::path home = test::fresh_app_home("gui_script_home");
  App app(test::quiet_options());
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  app.tick();
  const core::EntityId box = app.document.find_by_name(core::EntityKind::Grid, "box");
  if (box != core::kNoEntity) app.document.remove(box);  // the plan grid only: quick
  app.undo_stack.clear();
  const double E_before = app.document.settings().material.E;

  ScriptRunner script;
  script.load(
      write_script(home,
                   "set material.E=60000\n"
                   "analyse\n"
                   "layer adit.visualizer.cutting_plane:orientation=plan\n"
                   "layer-set adit.visualizer.cutting_plane positions=0.5 orientation=east-west\n"
                   "view iso\n"
                   "view along adit.visualizer.cutting_plane\n"
                   "layer-hide adit.visualizer.cutting_plane\n"
                   "save " +
                       (home / "saved.adit").string() + "\n")
          .string());
  run_to_end(app, script);
  CHECK_FALSE(script.failed());
  CHECK(script.finished());
  CHECK(app.document.settings().material.E == 60000.0);
  CHECK(app.has_solution());  // analyse waited for its results
  const core::EntityId plane = layer_named(app, "adit.visualizer.cutting_plane");
  REQUIRE(plane != core::kNoEntity);
  const auto& layer = std::get<core::VisualLayerData>(app.document.at(plane).data);
  CHECK_FALSE(layer.visible);
  CHECK(layer.parameters.text("positions") == "0.5");
  // Looking straight at the east-west plane (normal north), orthographic.
  CHECK(app.viewport.camera().orthographic());
  CHECK(app.viewport.camera().forward().y == Approx(-1.0).margin(1e-5));
  // The saved model holds the value set.
  const core::Model saved = core::load_model((home / "saved.adit").string());
  CHECK(saved.material.E == 60000.0);
  // Each action is an undo step: undoing them all brings the old modulus back.
  while (app.undo_stack.can_undo()) app.undo();
  CHECK(app.document.settings().material.E == E_before);
}

TEST_CASE("set changes a grid, a solver parameter and a layer, one undo step each", "[gui][script]") {
  const fs::path home = test::fresh_app_home("gui_script_set_home");
  App app(test::quiet_options());
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  app.tick();
  const core::EntityId box = app.document.find_by_name(core::EntityKind::Grid, "box");
  if (box != core::kNoEntity) app.document.remove(box);
  app.undo_stack.clear();
  const std::vector<core::EntityId> grids = app.document.ids(core::EntityKind::Grid);
  REQUIRE(grids.size() == 1);
  const core::GridSpec grid_before = std::get<core::GridData>(app.document.at(grids[0]).data).spec;
  const std::size_t layers_before = app.document.ids(core::EntityKind::VisualLayer).size();

  ScriptRunner script;
  script.load(write_script(home,
                           "layer adit.visualizer.cutting_plane:orientation=plan\n"
                           "set grids[0].cells=[10,12,0]\n"
                           "set analysis.parameters.threads=1\n"
                           "set visuals[" + std::to_string(layers_before) + "].parameters.positions=\"0.25\"\n")
                  .string());
  run_to_end(app, script);
  CHECK_FALSE(script.failed());
  const auto& grid = std::get<core::GridData>(app.document.at(grids[0]).data);
  CHECK(grid.spec.cells == std::array<int, 3>{10, 12, 0});
  CHECK(grid.grid.dims == std::array<int, 3>{11, 13, 1});  // the lattice follows its spec
  CHECK(app.document.settings().analysis.parameters.integer("threads") == 1);
  const core::EntityId plane = layer_named(app, "adit.visualizer.cutting_plane");
  REQUIRE(plane != core::kNoEntity);
  CHECK(std::get<core::VisualLayerData>(app.document.at(plane).data).parameters.text("positions") == "0.25");

  app.undo();  // the layer's position
  CHECK(std::get<core::VisualLayerData>(app.document.at(plane).data).parameters.text("positions") != "0.25");
  app.undo();  // the solver parameter
  const ParamValues& solver = app.document.settings().analysis.parameters;
  CHECK_FALSE((solver.has("threads") && solver.integer("threads") == 1));
  app.undo();  // the grid
  CHECK(std::get<core::GridData>(app.document.at(grids[0]).data).spec == grid_before);
}

TEST_CASE("a failing script line stops the script and names the file and line", "[gui][script]") {
  const fs::path home = test::fresh_app_home("gui_script_errors_home");
  App app(test::quiet_options());
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  app.tick();
  struct Case {
    const char* script;
    const char* error;
  } cases[] = {
      {"fit\nset material.nu=0.7\nsave x.adit\n", "test.script:2: set material.nu=0.7"},
      {"set grids.box=1\n", "test.script:1: --set grids.box=1: grids is not an object"},
      {"set excavations[0].name=cave\n",
       "test.script:1: set excavations[0].name: a script sets material.*, field_stress.*, analysis.parameters.*"},
      {"set grids[0].cells=[10,10,-1]\n", "test.script:1: set grids[0].cells=[10,10,-1]: grids[0].cells"},
      {"view plan\nlayer-hide nothing\n", "test.script:2: no visual layer named 'nothing'"},
      {"zoom -1\n", "test.script:1: the zoom factor must be above 0"},
      {"view along nothing\n", "test.script:1: no visual layer named 'nothing'"},
      {"analyse now\n", "test.script:1: usage: analyse [force]"},
      {"set material.E=70000\nquit\n", "test.script:2: quit: the model has unsaved changes"},
  };
  for (const Case& c : cases) {
    INFO(c.script);
    ScriptRunner script;
    script.load(write_script(home, c.script).string());
    run_to_end(app, script);
    CHECK(script.failed());
    CHECK(logged_error_containing(app, c.error));
  }
  CHECK_FALSE(fs::exists(fs::current_path() / "x.adit"));  // nothing after the failing line ran
  CHECK(app.document.settings().material.nu != 0.7);
}
