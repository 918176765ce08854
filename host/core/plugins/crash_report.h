// A plugin that crashes takes the process down, but with its name: the
// handlers installed here turn SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT
// raised while plugin code runs (plugin_call_marker.h) into
//
//   adit: plugin 'acme.failure_criterion.bad' (/path/bad.so) crashed in failure_margin (signal 11, Segmentation fault)
//
// on standard error and exit code kExitPluginCrashed. A crash outside plugin
// code goes on to the handler that was there before (a core dump, a
// sanitizer's report), as if nothing had been installed.
#pragma once

#include <cstddef>

namespace adit::core {

constexpr int kExitPluginCrashed = 70;

// program_name prefixes the message ("adit", "adit-gui"); it must stay
// valid for the life of the process. Call once, early in main().
void install_plugin_crash_handler(const char* program_name);

// "plugin 'ID' (PATH) in METHOD" for the call in progress, written into
// buffer (always terminated); false, and buffer empty, when no plugin code
// runs. Async-signal-safe, for a handler's message.
bool describe_running_plugin(char* buffer, std::size_t size, const char* between = " in ");

// Appends text to buffer at *used, truncating; async-signal-safe.
void append_text(char* buffer, std::size_t size, std::size_t* used, const char* text);
void append_number(char* buffer, std::size_t size, std::size_t* used, long number);

}  // namespace adit::core
