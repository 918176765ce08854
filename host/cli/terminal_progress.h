// Progress on the terminal for long commands, and Ctrl+C as cancellation:
// the first SIGINT asks the running work to stop at its next check(); the
// command then exits cleanly (code 130) with its outputs untouched. Work
// that does not stop (a plugin that never checks, or hangs) cannot keep the
// program: a second Ctrl+C, or 1 s without the work returning, prints that
// it stopped, naming the plugin call in progress, and exits 130 at once,
// writing nothing more.
#pragma once

#include <adit/progress.h>

#include <chrono>
#include <string>

namespace adit::cli {

class TerminalProgress final : public Progress {
 public:
  // Installs the SIGINT handler (and the 1 s watchdog's SIGALRM handler) for
  // the lifetime of this object.
  TerminalProgress();
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void report(double fraction, const std::string& stage) override;
  bool cancelled() const override;
  // Ends the current progress line.
  void finish();

 private:
  bool interactive_;
  std::string last_stage_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace adit::cli
