#include "core/plugins/crash_report.h"

#include "core/plugins/guarded_object.h"
#include "core/plugins/loaded_library.h"
#include "core/plugins/plugin_call_marker.h"

#include <unistd.h>
#include <csignal>
#include <cstring>

namespace adit::core {

namespace {

const int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr int kSignalCount = sizeof(kCrashSignals) / sizeof(kCrashSignals[0]);
struct sigaction previous_actions[kSignalCount];
const char* program = "adit";
// Room for the handler when the crash is a stack overflow on the main thread.
alignas(16) char alternate_stack[64 * 1024];

const char* signal_name(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "Segmentation fault";
    case SIGBUS:
      return "Bus error";
    case SIGFPE:
      return "Floating point exception";
    case SIGILL:
      return "Illegal instruction";
    case SIGABRT:
      return "Aborted";
  }
  return "signal";
}

extern "C" void on_crash(int signal, siginfo_t* info, void*) {
  const char* method = nullptr;
  const PluginLink* link = plugin_call_in_progress(&method);
  if (!link) {
    // Not ours: hand the crash to whoever was there before. A fault the
    // processor raised happens again on return, now to that handler, with
    // its real address; abort() raises again itself; a signal sent from
    // outside is sent on.
    for (int i = 0; i < kSignalCount; ++i)
      if (kCrashSignals[i] == signal) sigaction(signal, &previous_actions[i], nullptr);
    if (info && info->si_code <= 0 && signal != SIGABRT) raise(signal);
    return;
  }
  char message[2048];
  std::size_t used = 0;
  // On a line of its own, whatever progress line was being drawn.
  append_text(message, sizeof message, &used, "\n");
  append_text(message, sizeof message, &used, program);
  append_text(message, sizeof message, &used, ": ");
  char plugin[1900];
  describe_running_plugin(plugin, sizeof plugin, " crashed in ");
  append_text(message, sizeof message, &used, plugin);
  append_text(message, sizeof message, &used, " (signal ");
  append_number(message, sizeof message, &used, signal);
  append_text(message, sizeof message, &used, ", ");
  append_text(message, sizeof message, &used, signal_name(signal));
  append_text(message, sizeof message, &used, ")\n");
  ssize_t ignored = write(STDERR_FILENO, message, used);
  (void)ignored;
  _exit(kExitPluginCrashed);
}

}  // namespace

void append_text(char* buffer, std::size_t size, std::size_t* used, const char* text) {
  if (size == 0) return;
  while (text && *text && *used + 1 < size) buffer[(*used)++] = *text++;
  buffer[*used] = '\0';
}

void append_number(char* buffer, std::size_t size, std::size_t* used, long number) {
  char digits[24];
  int count = 0;
  unsigned long value =
      number < 0 ? 0UL - static_cast<unsigned long>(number) : static_cast<unsigned long>(number);
  do {
    digits[count++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  if (number < 0) digits[count++] = '-';
  char text[24];
  for (int i = 0; i < count; ++i) text[i] = digits[count - 1 - i];
  text[count] = '\0';
  append_text(buffer, size, used, text);
}

bool describe_running_plugin(char* buffer, std::size_t size, const char* between) {
  std::size_t used = 0;
  if (size > 0) buffer[0] = '\0';
  const char* method = nullptr;
  const PluginLink* link = plugin_call_in_progress(&method);
  if (!link) return false;
  append_text(buffer, size, &used, "plugin '");
  append_text(buffer, size, &used, link->component_id.c_str());
  append_text(buffer, size, &used, "'");
  if (link->library) {
    append_text(buffer, size, &used, " (");
    append_text(buffer, size, &used, link->library->path().c_str());
    append_text(buffer, size, &used, ")");
  }
  append_text(buffer, size, &used, between);
  append_text(buffer, size, &used, method ? method : "a call");
  return true;
}

void install_plugin_crash_handler(const char* program_name) {
  program = program_name;
  stack_t stack{};
  stack.ss_sp = alternate_stack;
  stack.ss_size = sizeof alternate_stack;
  sigaltstack(&stack, nullptr);
  for (int i = 0; i < kSignalCount; ++i) {
    struct sigaction action {};
    action.sa_sigaction = on_crash;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_ONSTACK | SA_SIGINFO;
    sigaction(kCrashSignals[i], &action, &previous_actions[i]);
  }
}

}  // namespace adit::core
