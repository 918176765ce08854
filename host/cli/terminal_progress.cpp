#include "terminal_progress.h"

#include "core/plugins/crash_report.h"

#include <sys/time.h>
#include <unistd.h>
#include <atomic>
#include <csignal>
#include <cstdio>

namespace adit::cli {
namespace {

std::atomic<bool> interrupt_requested{false};
struct sigaction previous_sigint, previous_sigalrm;

// Async-signal-safe: formats with the crash report's helpers, write(2),
// _exit(2). Outputs are written atomically, so stopping here leaves the
// previous ones as they were.
[[noreturn]] void stop_now() {
  char message[2048];
  std::size_t used = 0;
  core::append_text(message, sizeof message, &used, "\nadit: stopped on Ctrl+C");
  char plugin[1900];
  if (core::describe_running_plugin(plugin, sizeof plugin, " did not return from ")) {
    core::append_text(message, sizeof message, &used, "; ");
    core::append_text(message, sizeof message, &used, plugin);
  }
  core::append_text(message, sizeof message, &used, "\n");
  ssize_t ignored = write(STDERR_FILENO, message, used);
  (void)ignored;
  _exit(130);
}

extern "C" void on_sigint(int) {
  if (interrupt_requested.exchange(true)) stop_now();  // the second Ctrl+C
  // The work gets 1 s to notice and return.
  itimerval deadline{};
  deadline.it_value.tv_sec = 1;
  setitimer(ITIMER_REAL, &deadline, nullptr);
}

extern "C" void on_deadline(int) {
  stop_now();
}

void install(int signal, void (*handler)(int), struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(signal, &action, previous);
}

}  // namespace

TerminalProgress::TerminalProgress() : interactive_(isatty(STDERR_FILENO) != 0) {
  interrupt_requested.store(false);
  install(SIGALRM, on_deadline, &previous_sigalrm);
  install(SIGINT, on_sigint, &previous_sigint);
}

TerminalProgress::~TerminalProgress() {
  finish();
  sigaction(SIGINT, &previous_sigint, nullptr);
  // The work returned: no watchdog once it is gone.
  itimerval off{};
  setitimer(ITIMER_REAL, &off, nullptr);
  sigaction(SIGALRM, &previous_sigalrm, nullptr);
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

bool TerminalProgress::cancelled() const {
  return interrupt_requested.load();
}

void TerminalProgress::finish() {
  if (interactive_ && !last_stage_.empty()) std::fputc('\n', stderr);
  last_stage_.clear();
  last_percent_ = -1;
}

}  // namespace adit::cli
