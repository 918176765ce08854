#include "core/plugins/library_probe.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

extern char** environ;

namespace adit::core {

namespace {

// Kept short in a refusal: the end of what the probe printed on stderr.
std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t newline = text.rfind('\n');
  std::string line = newline == std::string::npos ? text : text.substr(newline + 1);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) == 0) read = fds[0], write = fds[1];
  }
  ~Pipe() {
    if (read >= 0) ::close(read);
    if (write >= 0) ::close(write);
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

struct Outputs {
  std::string verdict, errors;
  bool finished = false;  // both pipes reached end of file
};

// Reads both pipes until they close or the deadline passes.
Outputs read_until(int verdict_fd, int error_fd, std::chrono::steady_clock::time_point deadline) {
  Outputs out;
  pollfd fds[2] = {{verdict_fd, POLLIN, 0}, {error_fd, POLLIN, 0}};
  int open = 2;
  char buffer[4096];
  while (open > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return out;
    const int ready = ::poll(fds, 2, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return out;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fds[i].fd = -1;
        --open;
        continue;
      }
      std::string& target = i == 0 ? out.verdict : out.errors;
      if (target.size() < (1u << 24)) target.append(buffer, static_cast<std::size_t>(n));
    }
  }
  out.finished = true;
  return out;
}

// Waits for the child, killing it when it has not ended by the deadline.
int reap(pid_t child, std::chrono::steady_clock::time_point deadline, bool* killed) {
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) return status;
    if (done < 0 && errno != EINTR) return status;
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  *killed = true;
  ::kill(child, SIGKILL);
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string seconds_text(std::chrono::milliseconds timeout) {
  const double seconds = static_cast<double>(timeout.count()) / 1000.0;
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

}  // namespace

ProbeVerdict verdict_from_json_text(const std::string& text) {
  const nlohmann::json verdict = nlohmann::json::parse(text);
  ProbeVerdict result;
  result.accepted = verdict.at("accepted").get<bool>();
  result.reason = verdict.at("reason").get<std::string>();
  if (!result.accepted && result.reason.empty()) result.reason = "refused by the probe";
  return result;
}

ProbeVerdict probe_library(const std::string& probe_program, const std::string& library,
                           std::chrono::milliseconds timeout) {
  Pipe verdict_pipe, error_pipe;
  if (verdict_pipe.read < 0 || error_pipe.read < 0)
    return {false, std::string("cannot start the plugin probe: ") + std::strerror(errno), false};

  // The probe writes its verdict on descriptor 3; the library's own prints
  // go to 1 and 2 and cannot spoil it.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, error_pipe.write, 1);
  posix_spawn_file_actions_adddup2(&actions, error_pipe.write, 2);
  posix_spawn_file_actions_adddup2(&actions, verdict_pipe.write, 3);
  // Signals blocked or ignored by the host (a GUI thread's mask) stay out of
  // the child, so its crash is its own and SIGINT stops it.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigfillset(&defaults);
  sigdelset(&defaults, SIGKILL);
  sigdelset(&defaults, SIGSTOP);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::string program = probe_program, file = library;
  char* argv[] = {program.data(), file.data(), nullptr};
  pid_t child = -1;
  const int spawned = ::posix_spawn(&child, program.c_str(), &actions, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  verdict_pipe.close_write();
  error_pipe.close_write();
  if (spawned != 0)
    return {false, "cannot start the plugin probe " + probe_program + ": " + std::strerror(spawned),
            false};

  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const Outputs outputs = read_until(verdict_pipe.read, error_pipe.read, deadline);
  bool killed = false;
  const int status =
      reap(child, outputs.finished ? deadline + std::chrono::seconds(1) : deadline, &killed);

  if (killed)
    return {false, "did not finish in the probe within " + seconds_text(timeout) +
                       " s (hangs while loading)"};
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    // Ctrl+C reaches the probe too (the same process group): not its fault.
    if (signal == SIGINT || signal == SIGTERM || signal == SIGHUP || signal == SIGKILL ||
        signal == SIGQUIT)
      return {false,
              "the plugin probe was stopped by signal " + std::to_string(signal) + " (" +
                  strsignal(signal) + ")",
              false};
    return {false, "crashed in the probe: signal " + std::to_string(signal) + " (" +
                       strsignal(signal) + ")"};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  try {
    if (!outputs.verdict.empty() && code == 0) return verdict_from_json_text(outputs.verdict);
  } catch (const std::exception&) {
    // fall through: an unreadable verdict is the probe's failure
  }
  std::string reason = "the plugin probe failed (exit code " + std::to_string(code) + ")";
  const std::string detail = last_line(outputs.errors);
  if (!detail.empty()) reason += ": " + detail;
  return {false, reason};
}

}  // namespace adit::core
