#include "terminal_progress.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace adit::cli {
namespace {

std::atomic<bool> interrupt_requested{false};
void (*previous_handler)(int) = SIG_DFL;

extern "C" void on_sigint(int) { interrupt_requested.store(true); }

}  // namespace

TerminalProgress::TerminalProgress() : interactive_(isatty(STDERR_FILENO) != 0) {
  interrupt_requested.store(false);
  previous_handler = std::signal(SIGINT, on_sigint);
}

TerminalProgress::~TerminalProgress() {
  finish();
  std::signal(SIGINT, previous_handler);
}

void TerminalProgress::report(double fraction, const std::string& stage) {
  int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent < 0) percent = 0;
  if (percent > 100) percent = 100;
  auto now = std::chrono::steady_clock::now();
  bool new_stage = stage != last_stage_;
  if (!new_stage && percent == last_percent_) return;
  // Non-interactive output (logs, CI) gets a line per stage and per 25%.
  if (!interactive_ && !new_stage && percent / 25 == last_percent_ / 25) return;
  if (interactive_ && !new_stage && percent != 100 &&
      now - last_print_ < std::chrono::milliseconds(100))
    return;
  if (interactive_) {
    if (new_stage && !last_stage_.empty()) std::fputc('\n', stderr);
    std::fprintf(stderr, "\r%-40s %3d%%", stage.c_str(), percent);
  } else {
    std::fprintf(stderr, "%s %d%%\n", stage.c_str(), percent);
  }
  std::fflush(stderr);
  last_stage_ = stage;
  last_percent_ = percent;
  last_print_ = now;
}

bool TerminalProgress::cancelled() const { return interrupt_requested.load(); }

void TerminalProgress::finish() {
  if (interactive_ && !last_stage_.empty()) std::fputc('\n', stderr);
  last_stage_.clear();
  last_percent_ = -1;
}

}  // namespace adit::cli
