// run_isolated tells a return from a crash, a hang and an early exit.
#include "core/conformance/isolated_call.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <stdexcept>
#include <unistd.h>

using adit::core::conformance::IsolatedOutcome;
using adit::core::conformance::run_isolated;

TEST_CASE("a function that returns passes its text back, long or empty") {
  IsolatedOutcome o = run_isolated([] { return std::string(100000, 'x') + "end"; }, 10);
  CHECK(o.status == IsolatedOutcome::Status::Finished);
  CHECK(o.text.size() == 100003);
  CHECK(run_isolated([] { return std::string(); }, 10).text.empty());
}

TEST_CASE("a crash is reported with its signal") {
  IsolatedOutcome o = run_isolated([]() -> std::string { std::raise(SIGSEGV); return "survived"; }, 10);
  CHECK(o.status == IsolatedOutcome::Status::Crashed);
  CHECK_THAT(o.text, Catch::Contains("signal 11"));
}

TEST_CASE("a hang is stopped after the timeout") {
  IsolatedOutcome o = run_isolated([]() -> std::string { ::sleep(30); return "late"; }, 1);
  CHECK(o.status == IsolatedOutcome::Status::TimedOut);
  CHECK(o.text == "did not finish within 1 s");
}

TEST_CASE("ending the process without returning is not mistaken for success") {
  IsolatedOutcome o = run_isolated([]() -> std::string { ::_exit(0); }, 10);
  CHECK(o.status == IsolatedOutcome::Status::Crashed);
  CHECK(o.text == "ended the process without returning");
  CHECK(run_isolated([]() -> std::string { ::_exit(3); }, 10).text == "exited the process with code 3");
}

TEST_CASE("an exception escaping the function is described") {
  IsolatedOutcome o = run_isolated([]() -> std::string { throw std::runtime_error("boom"); }, 10);
  CHECK(o.status == IsolatedOutcome::Status::Finished);
  CHECK(o.text == "uncaught exception: boom");
}
