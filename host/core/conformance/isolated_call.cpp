#include "core/conformance/isolated_call.h"

#include <adit/error.h>

#include <csignal>
#include <cstring>
#include <exception>

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace adit::core::conformance {

namespace {

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Written before the result, so a child that ended the process itself
// (exit(0) inside plugin code) is told apart from one that returned "".
const std::string kReturned = "returned:";

}  // namespace

IsolatedOutcome run_isolated(const std::function<std::string()>& fn, int timeout_seconds) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw Error(std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw Error(std::string("cannot fork: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    // A crash must end the child: handlers the parent installed (a test
    // framework's, a crash reporter's) would otherwise run in it.
    for (int crash_signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS}) ::signal(crash_signal, SIG_DFL);
    const rlimit no_core{0, 0};  // an expected crash leaves no core file behind
    ::setrlimit(RLIMIT_CORE, &no_core);
    std::string text;
    try {
      text = fn();
    } catch (const std::exception& e) {
      text = std::string("uncaught exception: ") + e.what();
    } catch (...) {
      text = "uncaught exception of unknown type";
    }
    write_all(pipe_fds[1], kReturned + text);
    ::close(pipe_fds[1]);
    ::_exit(0);  // no static destructors or atexit handlers in the child
  }

  ::close(pipe_fds[1]);
  std::string text;
  bool timed_out = false;
  const int timeout_ms = timeout_seconds * 1000;
  int waited_ms = 0;
  char buffer[4096];
  for (;;) {
    pollfd pfd{pipe_fds[0], POLLIN, 0};
    const int slice_ms = 100;
    int ready = ::poll(&pfd, 1, slice_ms);
    if (ready > 0) {
      ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
      if (n > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      break;  // end of file: the child closed its end or died
    }
    if (ready < 0 && errno != EINTR) break;
    waited_ms += slice_ms;
    if (waited_ms >= timeout_ms) {
      timed_out = true;
      ::kill(child, SIGKILL);
      break;
    }
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }

  IsolatedOutcome outcome;
  if (timed_out) {
    outcome.status = IsolatedOutcome::Status::TimedOut;
    outcome.text = "did not finish within " + std::to_string(timeout_seconds) + " s";
  } else if (WIFSIGNALED(status)) {
    outcome.status = IsolatedOutcome::Status::Crashed;
    outcome.text = std::string("crashed (signal ") + std::to_string(WTERMSIG(status)) + ", " +
                   strsignal(WTERMSIG(status)) + ")";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    outcome.status = IsolatedOutcome::Status::Crashed;
    outcome.text = "exited the process with code " + std::to_string(WEXITSTATUS(status));
  } else if (text.compare(0, kReturned.size(), kReturned) != 0) {
    outcome.status = IsolatedOutcome::Status::Crashed;
    outcome.text = "ended the process without returning";
  } else {
    outcome.text = text.substr(kReturned.size());
  }
  return outcome;
}

}  // namespace adit::core::conformance
