// The desktop program's state that needs no window: the log, recent files,
// crash recovery and the background worker.
#include "gui/log.h"
#include "gui/recent_files.h"
#include "gui/recovery.h"
#include "gui/worker.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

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

TEST_CASE("recovery: found after an unclean end, gone after discard", "[gui]") {
  const fs::path folder = fresh_folder("recovery");
  Recovery recovery(folder.string(), std::chrono::seconds(0));
  CHECK_FALSE(recovery.found());
  CHECK(recovery.due());  // interval 0
  // What App::autosave does: write the model file, then record its source.
  std::ofstream(recovery.model_path()) << "{}";
  recovery.saved("/models/stope.adit");

  Recovery next_session(folder.string());
  CHECK(next_session.found());
  CHECK(next_session.source_of_found() == "/models/stope.adit");
  CHECK(next_session.age_of_found() == "less than a minute ago");
  CHECK_FALSE(next_session.due());  // default interval of minutes
  next_session.discard();
  CHECK_FALSE(Recovery(folder.string()).found());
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
