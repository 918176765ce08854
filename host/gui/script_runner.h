// `adit-gui --script FILE` run from the frame loop, a line at a time: a line
// runs only once the work the previous ones started is done (the worker's
// open, rebuild or analysis job, a picture waiting for its frame), so every
// `picture` line writes its own file and one after `analyse` shows the
// results. The first failing line stops the script with "FILE:LINE: ...".
//
//   ScriptRunner script;
//   script.load(path);                        // every frame:
//   if (!script.finished()) script.step(app);
#pragma once

#include <string>
#include <vector>

namespace adit::gui {

class App;

class ScriptRunner {
 public:
  // Reads the whole file; throws adit::Error when it cannot be read.
  void load(const std::string& path);
  bool loaded() const { return !path_.empty(); }
  // Runs lines until one starts work that takes frames, or the script ends
  // or fails (the error then goes to the log, naming the line).
  void step(App& app);
  bool finished() const { return !loaded() || next_ >= lines_.size() || failed_; }
  bool failed() const { return failed_; }

 private:
  bool waiting(const App& app);
  void fail(App& app, std::size_t line_index, const std::string& message);
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
  bool failed_ = false;
  // After `analyse`: once the worker is idle, the results must be there.
  bool expect_solution_ = false;
  std::size_t analysis_line_ = 0;
};

}  // namespace adit::gui
