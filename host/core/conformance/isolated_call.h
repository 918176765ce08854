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
// "uncaught exception: <what>". Deterministic output order: the child's
// stdout/stderr are left as they are.
IsolatedOutcome run_isolated(const std::function<std::string()>& fn, int timeout_seconds);

}  // namespace adit::core::conformance
