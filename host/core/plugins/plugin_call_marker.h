// Which plugin call is in progress, for the crash and Ctrl+C handlers: every
// guarded call (guarded_object.h) marks its thread's slot for its duration.
// Marking is a few relaxed atomic stores, cheap enough for a call per point;
// reading is async-signal-safe (no allocation, no locks).
//
//   { PluginCallMark mark(link, "failure_margin"); /* plugin code */ }
//   const PluginLink* running = plugin_call_in_progress(&method);  // in a handler
#pragma once

namespace adit::core {

struct PluginLink;

// Marks the calling thread as running `method` of link's component until
// destroyed; nests (the outer call is restored). `link` and `method` must
// outlive the mark.
class PluginCallMark {
 public:
  PluginCallMark(const PluginLink& link, const char* method);
  ~PluginCallMark();
  PluginCallMark(const PluginCallMark&) = delete;
  PluginCallMark& operator=(const PluginCallMark&) = delete;

 private:
  int slot_;
  const PluginLink* previous_link_;
  const char* previous_method_;
};

// The call in progress on this thread, else on any thread (a plugin's own
// worker thread has no mark of its own); nullptr when no plugin code runs.
// Async-signal-safe.
const PluginLink* plugin_call_in_progress(const char** method);

}  // namespace adit::core
