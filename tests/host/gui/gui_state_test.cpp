// The desktop program's state that needs no window: the log, recent files,
// crash recovery and the background worker.
#include "gui/log.h"
#include "gui/recent_files.h"
#include "gui/recovery.h"
#include "gui/worker.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::path(ADIT_BINARY_DIR) / "tests" / "gui_state" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace

TEST_CASE("recent files: newest first, no duplicates, at most ten, kept on disk", "[gui]") {
  const fs::path store = fresh_folder("recent") / "recent-files.txt";
  {
    RecentFiles recent(store.string());
    CHECK(recent.paths().empty());
    for (int i = 0; i < 12; ++i) recent.add("/models/m" + std::to_string(i) + ".adit");
    recent.add("/models/m5.adit");
    REQUIRE(recent.paths().size() == 10);
    CHECK(recent.paths()[0] == "/models/m5.adit");
    CHECK(recent.paths()[1] == "/models/m11.adit");
  }
  RecentFiles again(store.string());
  REQUIRE(again.paths().size() == 10);
  CHECK(again.paths()[0] == "/models/m5.adit");
  again.clear();
  CHECK(RecentFiles(store.string()).paths().empty());
}

TEST_CASE("recovery: each session keeps and removes only its own files", "[gui]") {
  const fs::path folder = fresh_folder("recovery");
  Recovery crashed(folder.string(), std::chrono::seconds(0));
  CHECK(crashed.left_behind().empty());
  CHECK(crashed.due());  // interval 0
  // What App::autosave does: write the model file, then record its source.
  std::ofstream(crashed.model_path()) << "{}";
  crashed.saved("/models/stope.adit");
  // ... and the session dies here, without discard().

  Recovery next(folder.string());
  CHECK(next.model_path() != crashed.model_path());
  const auto left = next.left_behind();
  REQUIRE(left.size() == 1);
  CHECK(left[0].model_path == crashed.model_path());
  CHECK(left[0].source == "/models/stope.adit");
  CHECK(Recovery::age(left[0]) == "less than a minute ago");
  CHECK_FALSE(next.due());  // default interval of minutes
  CHECK(next.left_for("/models/stope.adit").has_value());
  CHECK(next.left_for("/models/../models/stope.adit").has_value());  // the same file
  CHECK_FALSE(next.left_for("/models/drift.adit").has_value());
  CHECK(next.newest_left()->model_path == crashed.model_path());

  // A later session that autosaves and exits cleanly leaves the crashed
  // session's work where it was.
  std::ofstream(next.model_path()) << "{}";
  next.saved("/models/drift.adit");
  next.discard();
  CHECK_FALSE(fs::exists(next.model_path()));
  REQUIRE(Recovery(folder.string()).left_behind().size() == 1);

  Recovery::remove(left[0]);  // declined
  CHECK(Recovery(folder.string()).left_behind().empty());
  CHECK(fs::is_empty(folder));
}

TEST_CASE("recovery: the newest left work comes first, an older Adit's file is found", "[gui]") {
  const fs::path folder = fresh_folder("recovery_order");
  std::ofstream(folder / "recovery.adit") << "{}";  // the single file of Adit before sessions had their own
  std::ofstream(folder / "recovery.source") << "/models/old.adit\n";
  fs::last_write_time(folder / "recovery.adit", fs::file_time_type::clock::now() - std::chrono::hours(3));
  Recovery crashed(folder.string(), std::chrono::seconds(0));
  std::ofstream(crashed.model_path()) << "{}";
  crashed.saved("");  // a new document, never saved
  std::ofstream(folder / "notes.adit") << "{}";  // not recovery data
  const auto left = Recovery(folder.string()).left_behind();
  REQUIRE(left.size() == 2);
  CHECK(left[0].model_path == crashed.model_path());
  CHECK(left[0].source.empty());
  CHECK(left[1].source == "/models/old.adit");
  CHECK(Recovery::age(left[1]) == "3 hours ago");
}

TEST_CASE("worker: runs off the GUI thread, finishes on poll, reports errors", "[gui]") {
  Log log;
  Worker worker(log);
  const auto gui_thread = std::this_thread::get_id();
  std::thread::id job_thread;
  bool finished = false;
  REQUIRE(worker.start("count", [&](Progress& p) {
    job_thread = std::this_thread::get_id();
    p.report(0.5, "half");
  }, [&] { finished = std::this_thread::get_id() == gui_thread; }));
  worker.wait();
  CHECK(finished);
  CHECK(job_thread != gui_thread);
  CHECK_FALSE(worker.busy());

  REQUIRE(worker.start("fail", [](Progress&) { throw Error("file 'x.obj' line 3: bad vertex"); }, [] {}));
  worker.wait();
  const auto lines = log.lines();
  REQUIRE_FALSE(lines.empty());
  CHECK(lines.back().level == LogLevel::Error);
  CHECK(lines.back().text == "fail: file 'x.obj' line 3: bad vertex");
}

TEST_CASE("worker: Cancel stops a job at its next check", "[gui]") {
  Log log;
  Worker worker(log);
  bool finished = false;
  REQUIRE(worker.start("long", [](Progress& p) {
    for (int i = 0; i < 10000; ++i) {
      p.check();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }, [&] { finished = true; }));
  CHECK(worker.busy());
  CHECK_FALSE(worker.start("second", [](Progress&) {}, [] {}));  // one job at a time
  worker.cancel();
  worker.wait();
  CHECK_FALSE(finished);
  CHECK(log.lines().back().text == "long: cancelled");
}

TEST_CASE("worker: Cancel after the job returned but before it is polled discards its result", "[gui]") {
  Log log;
  Worker worker(log);
  std::atomic<bool> returned{false};
  bool finished = false;
  REQUIRE(worker.start("quick", [&](Progress&) { returned = true; }, [&] { finished = true; }));
  while (!returned) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the job has most likely ended too
  worker.cancel();
  worker.wait();
  CHECK_FALSE(worker.busy());
  CHECK_FALSE(finished);
  CHECK(log.lines().back().text == "quick: cancelled");
}

TEST_CASE("worker: a job that ignores Cancel is abandoned within the grace period, and the next job runs", "[gui]") {
  Log log;
  Worker worker(log);
  worker.set_grace(std::chrono::milliseconds(300));
  worker.set_blame([] { return std::string("plugin 'test.failure_criterion.hanging' in sigma1_at_failure"); });
  // Stands for a plugin that hangs: it never checks; released at the end so
  // the thread does not outlive the test.
  auto release = std::make_shared<std::atomic<bool>>(false);
  bool finished = false;
  REQUIRE(worker.start("Analysis", [release](Progress&) {
    while (!*release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }, [&] { finished = true; }));
  worker.cancel();
  const auto start = std::chrono::steady_clock::now();
  while (worker.busy() && std::chrono::steady_clock::now() - start < std::chrono::seconds(5)) {
    worker.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK_FALSE(worker.busy());
  CHECK(seconds >= 0.3);
  CHECK(seconds < 1.0);
  CHECK(worker.abandoned() == 1);
  CHECK(log.lines().back().level == LogLevel::Error);
  CHECK_THAT(log.lines().back().text,
             Catch::StartsWith("Analysis: not responding 300 ms after Cancel; plugin "
                               "'test.failure_criterion.hanging' in sigma1_at_failure did not return."));

  // Control is back: the next job runs and finishes; the abandoned one,
  // when it returns at last, finishes nothing.
  bool second = false;
  REQUIRE(worker.start("second", [](Progress& p) { p.report(1.0, "done"); }, [&] { second = true; }));
  worker.wait();
  CHECK(second);
  *release = true;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  worker.poll();
  CHECK_FALSE(finished);
}
