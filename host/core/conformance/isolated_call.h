// Runs a piece of plugin code in a forked child process so that a crash
// (SIGSEGV, abort) or a hang becomes a failed check instead of taking the
// whole conformance run down.
#pragma once

#include <functional>
#include <string>

namespace adit::core::conformance {

struct IsolatedOutcome {
  enum class Status { Finished, Crashed, TimedOut };
  Status status = Status::Finished;
  std::string text;  // what the function returned (Finished), else a description
};

// fn runs in the child; its return value is sent back to the parent. An
// exception escaping fn is reported as Finished with text
// "uncaught exception: <what>". The child's stdout and stderr are the
// parent's. fork() copies only the calling thread: call this from a
// single-threaded program (the command line), not from the GUI.
IsolatedOutcome run_isolated(const std::function<std::string()>& fn, int timeout_seconds);

}  // namespace adit::core::conformance
