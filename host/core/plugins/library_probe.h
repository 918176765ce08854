// Runs a plugin library's code for the first time in a child process, so a
// library that crashes, hangs or throws while loading, registering or
// describing its components is refused instead of taking the host down.
// The child is the small program `adit-plugin-probe FILE`
// (host/probe/main.cpp), started with posix_spawn, which is safe from a
// multithreaded program (the desktop program) where a bare fork is not.
#pragma once

#include <chrono>
#include <string>

namespace adit::core {

struct ProbeVerdict {
  bool accepted = false;
  std::string reason;  // why it was refused: "crashed in the probe: signal 11 (Segmentation fault)"
  // False when the verdict says nothing about the library (the probe could
  // not start, or was interrupted from outside): not worth keeping.
  bool conclusive = true;
};

// Probes `library` with the probe program, killing it after `timeout`.
// Never throws for what the library does; a probe that cannot be started is
// a refusal naming the program.
ProbeVerdict probe_library(const std::string& probe_program, const std::string& library,
                           std::chrono::milliseconds timeout);

// Reads the verdict adit-plugin-probe prints on descriptor 3:
// {"accepted": bool, "reason": "...", "library": {...}, "components": [...]}
// (library and components as in `adit plugins --json`). Throws on bad JSON.
ProbeVerdict verdict_from_json_text(const std::string& text);

}  // namespace adit::core
