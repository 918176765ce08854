#include "gui/script_runner.h"

#include "gui/app.h"
#include "gui/script.h"

#include <adit/error.h>

#include <fstream>

namespace adit::gui {

void ScriptRunner::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the script '" + path + "'");
  lines_.clear();
  for (std::string line; std::getline(in, line);) lines_.push_back(line);
  path_ = path;
  next_ = 0;
  failed_ = false;
}

bool ScriptRunner::waiting(const App& app) {
  return app.worker.busy() || app.picture_pending() || app.modelling.rebuild_pending();
}

void ScriptRunner::fail(App& app, std::size_t line_index, const std::string& message) {
  failed_ = true;
  app.log.error(path_ + ":" + std::to_string(line_index + 1) + ": " + message);
}

void ScriptRunner::step(App& app) {
  while (!finished()) {
    if (waiting(app)) return;
    if (expect_solution_) {
      expect_solution_ = false;
      if (!app.has_solution()) {
        fail(app, analysis_line_, "the analysis gave no results (see the log)");
        return;
      }
    }
    const std::size_t index = next_++;
    try {
      const ScriptEffect effect = run_script_line(app, lines_[index]);
      if (effect == ScriptEffect::StartedAnalysis) {
        expect_solution_ = true;
        analysis_line_ = index;
      }
      if (effect == ScriptEffect::Quit) {
        next_ = lines_.size();
        app.request_quit();  // nothing unsaved: the line refuses otherwise
        return;
      }
      if (effect == ScriptEffect::Yield) return;
    } catch (const std::exception& e) {
      fail(app, index, e.what());
      return;
    }
  }
}

}  // namespace adit::gui
