// `adit-gui [MODEL]`: the desktop program. `--screenshot FILE.png
// [--frames N]` draws N frames, writes the last one and exits; with
// `--analyse` the model's analysis runs first (Analysis > Run), with
// `--pick` the viewport's centre is picked (the values panel shows); with
// `--check` Geometry > Check meshes runs (`--select N` then frames defect
// row N), with `--quality` the meshes are coloured by aspect ratio;
// `--script FILE` runs modelling actions (gui/script.h).
#include "gui/app.h"
#include "gui/orbit_bench.h"
#include "gui/panels.h"
#include "gui/script_runner.h"
#include "gui/window.h"

#include "core/plugins/crash_report.h"

#include <adit/error.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>

namespace {

struct CommandLine {
  adit::gui::AppOptions app;
  std::string screenshot;
  int frames = 5;
  bool analyse = false;
  bool pick = false;
  bool check = false;
  int select_defect = -1;
  bool quality = false;
  std::string script;  // modelling actions (gui/script.h)
  int orbit_bench = 0;  // frames of a timed orbit (gui/orbit_bench.h)
};

constexpr const char* kUsage =
    "usage: adit-gui [MODEL] [--screenshot FILE.png [--frames N]]\n\n"
    "  MODEL                 a model file (.adit) to open\n"
    "  --screenshot FILE     draw N frames, write the window to FILE (PNG), exit\n"
    "  --frames N            frames before the screenshot (default 5)\n"
    "  --analyse             run the analysis once the model is open\n"
    "  --pick                before the screenshot, pick the viewport's centre\n"
    "  --check               check the meshes once the model is open (Geometry menu)\n"
    "  --select N            after --check, frame and highlight defect row N (from 0)\n"
    "  --quality             colour the meshes by aspect ratio (View menu)\n"
    "  --script FILE         run modelling actions from FILE once the model is open\n"
    "  --orbit-bench N       once all is built, orbit a full turn in N timed frames, print, exit\n"
    "  --autosave SECONDS    how often unsaved work is kept for crash recovery (default 180)\n"
    "  --layer-patience SECONDS  how long a picture waits for a visual layer whose build shows\n"
    "                        no progress before it is drawn without it (default 60)\n";

bool parse(int argc, char** argv, CommandLine& line) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc) throw adit::Error(std::string(what) + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return false;
    } else if (arg == "--screenshot") {
      line.screenshot = value("--screenshot");
    } else if (arg == "--frames") {
      line.frames = std::stoi(value("--frames"));
      if (line.frames < 1) throw adit::Error("--frames must be at least 1");
    } else if (arg == "--pick") {
      line.pick = true;
    } else if (arg == "--analyse") {
      line.analyse = true;
    } else if (arg == "--check") {
      line.check = true;
    } else if (arg == "--select") {
      line.select_defect = std::stoi(value("--select"));
      if (line.select_defect < 0) throw adit::Error("--select needs a row number from 0");
    } else if (arg == "--script") {
      line.script = value("--script");
    } else if (arg == "--orbit-bench") {
      line.orbit_bench = std::stoi(value("--orbit-bench"));
      if (line.orbit_bench < 1) throw adit::Error("--orbit-bench needs a number of frames");
    } else if (arg == "--autosave") {
      const int seconds = std::stoi(value("--autosave"));
      if (seconds < 1) throw adit::Error("--autosave needs a number of seconds, at least 1");
      line.app.autosave_interval = std::chrono::seconds(seconds);
    } else if (arg == "--layer-patience") {
      const int seconds = std::stoi(value("--layer-patience"));
      if (seconds < 1) throw adit::Error("--layer-patience needs a number of seconds, at least 1");
      line.app.layer_patience = std::chrono::seconds(seconds);
    } else if (arg == "--quality") {
      line.quality = true;
    } else if (arg == "--demo-mesh") {  // hidden: a built-in test surface
      line.app.demo_mesh = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw adit::Error("unknown option '" + arg + "'");
    } else if (line.app.model.empty()) {
      line.app.model = arg;
    } else {
      throw adit::Error("unexpected argument '" + arg + "'");
    }
  }
  // A screenshot or benchmark run is unattended: no recovery question.
  line.app.offer_recovery = line.screenshot.empty() && line.orbit_bench == 0;
  return true;
}

// An unattended run fails when anything went wrong (the log's errors were
// printed to stderr as they happened).
bool logged_errors(const adit::gui::App& app) {
  for (const adit::gui::LogLine& logged : app.log.lines())
    if (logged.level == adit::gui::LogLevel::Error) return true;
  return false;
}

int run(const CommandLine& line) {
  adit::gui::MainWindow window(1280, 800, "Adit");
  adit::gui::App app(line.app);
  const bool screenshot = !line.screenshot.empty();
  int frames = 0;
  bool failed = false, analysis_started = false, check_started = false, defect_selected = false;
  bool script_done = false;
  adit::gui::ScriptRunner script;
  if (!line.script.empty()) {
    try {
      script.load(line.script);
    } catch (const std::exception& e) {
      app.log.error(e.what());
      script_done = true;
    }
  }
  if (line.quality) app.viewport.set_quality(adit::render::QualityMeasure::AspectRatio);
  adit::gui::OrbitBench bench(line.orbit_bench);
  while (!app.quit_requested()) {
    // Ready: opened, analysed when asked, scripted, meshes rebuilt.
    const bool ready = !app.worker.busy() && !app.modelling.rebuild_pending() &&
                       !app.layers.building() &&
                       (line.script.empty() || script_done) && (!line.analyse || (analysis_started && app.has_solution()));
    bench.before_frame(app.viewport, ready);
    if (bench.active() && line.analyse && analysis_started && !app.worker.busy() && !app.has_solution()) {
      std::cerr << "adit-gui: --orbit-bench: the analysis gave no results\n";
      failed = true;
      break;
    }
    if (window.close_requested()) {
      window.cancel_close();
      app.request_quit();
    }
    // A screenshot shows the loaded model: wait for the worker first.
    if (screenshot) app.worker.wait();
    window.begin_frame(!screenshot && !bench.active() && !app.worker.busy() &&
                       !app.layers.building() && !app.viewport.refine_pending());
    app.tick();
    // A line at a time, each after the work the previous one started (the
    // open job first, like --analyse): gui/script_runner.h.
    if (!script.finished() && !app.worker.busy()) {
      script.step(app);
      if (script.finished()) script_done = true;
      app.tick();  // the meshes its edits call for
    }
    // After the open job has filled the document and the script has run
    // (so the layers it adds are there when the results come).
    if (line.analyse && !analysis_started && !app.worker.busy() && !app.modelling.rebuild_pending() &&
        (line.script.empty() || script_done)) {
      app.run_analysis();
      analysis_started = true;
    }
    if (line.check && !check_started && !app.worker.busy()) {
      app.run_mesh_check();  // after the open job, like --analyse
      check_started = true;
    }
    if (check_started && !defect_selected && line.select_defect >= 0 && app.mesh_check.ran) {
      app.select_defect(std::size_t(line.select_defect));
      defect_selected = true;
    }
    adit::gui::draw_layout(app);
    window.set_title(app.title());
    window.render();
    // A few frames before the picture: the values panel sizes itself first.
    if (screenshot && line.pick && frames == std::max(0, line.frames - 4)) app.viewport.pick_centre(app.document);
    // The screenshot waits for pictures asked for (a script's `picture`,
    // within a generous number of frames) and for a still view drawn at the
    // full sample count (a few frames' grace for a layout still settling).
    ++frames;
    // Layer builds take what time they take (not frames); one that does
    // not return stops counting as building after the layers' patience.
    if (app.layers.building()) frames = std::min(frames, line.frames);
    if (screenshot && app.picture_pending() && frames >= line.frames + 100) {
      app.log.error("a picture asked for was not written in " + std::to_string(frames) + " frames");
      failed = true;
    }
    if (screenshot && frames >= line.frames && (!app.picture_pending() || failed) &&
        !app.layers.building() &&
        (line.script.empty() || script_done || failed) &&
        (!app.viewport.refine_pending() || frames >= line.frames + 10)) {
      try {
        adit::render::write_png(window.read_back_buffer(), line.screenshot);
        std::cout << "wrote " << line.screenshot << "\n";
      } catch (const std::exception& e) {
        std::cerr << "adit-gui: " << e.what() << "\n";
        failed = true;
      }
      failed |= logged_errors(app);
      window.swap();
      break;
    }
    window.swap();
    if (bench.active()) {
      window.finish();
      bench.after_frame();
      if (bench.done()) {
        const auto rect = app.viewport.image_rect();
        std::cout << bench.report(window.width(), window.height(), int(rect[2]), int(rect[3])) << std::endl;
        failed |= logged_errors(app);
        break;
      }
    }
  }
  app.viewport.release_gl();
  app.shutdown();
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A plugin that crashes is named on stderr (exit code 70); the recovery
  // file written before plugin work keeps the unsaved edit.
  adit::core::install_plugin_crash_handler("adit-gui");
  try {
    CommandLine line;
    if (!parse(argc, argv, line)) return 0;
    return run(line);
  } catch (const std::exception& e) {
    std::cerr << "adit-gui: " << e.what() << "\n" << kUsage;
    return 2;
  }
}
