// A results folder is replaced as a unit: cancelled or failed sets leave the
// old results whole, and killed runs' staging folders are cleaned up.
#include "core/io/result_set.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

// Cancelled once `after` calls of cancelled() have answered no.
class CancelAfter final : public adit::Progress {
 public:
  explicit CancelAfter(int after) : left_(after) {}
  void report(double, const std::string&) override {}
  bool cancelled() const override { return left_-- <= 0; }

 private:
  mutable int left_;
};

fs::path fresh_folder(const std::string& leaf) {
  const fs::path dir =
      fs::temp_directory_path() / ("adit_result_set_" + leaf + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST_CASE("a committed result set replaces the old files and writes the summary last") {
  const fs::path dir = fresh_folder("commit");
  write((dir / "walls.vtu").string(), "old walls");
  write((dir / "summary.json").string(), "old summary");
  adit::SilentProgress progress;
  {
    adit::core::ResultSet set(dir, progress);
    write(set.stage("walls.vtu"), "new walls");
    write(set.stage("box.vti"), "new box");
    CHECK(slurp(dir / "walls.vtu") == "old walls");  // nothing visible before commit
    set.commit("summary.json", "new summary");
  }
  CHECK(slurp(dir / "walls.vtu") == "new walls");
  CHECK(slurp(dir / "box.vti") == "new box");
  CHECK(slurp(dir / "summary.json") == "new summary");
  CHECK(entries(dir) == 3);  // no staging folder left
}

TEST_CASE("a result set cancelled while writing leaves the old results untouched") {
  const fs::path dir = fresh_folder("cancel");
  write((dir / "walls.vtu").string(), "old walls");
  write((dir / "box.vti").string(), "old box");
  write((dir / "summary.json").string(), "old summary");
  CancelAfter progress(1);  // Ctrl+C after the first file
  {
    adit::core::ResultSet set(dir, progress);
    write(set.stage("walls.vtu"), "new walls");
    CHECK_THROWS_AS(set.stage("box.vti"), adit::Cancelled);
  }
  CHECK(slurp(dir / "walls.vtu") == "old walls");
  CHECK(slurp(dir / "box.vti") == "old box");
  CHECK(slurp(dir / "summary.json") == "old summary");
  CHECK(entries(dir) == 3);
  // A new folder for a set that never finished is not left behind.
  CancelAfter at_once(0);
  CHECK_THROWS_AS(adit::core::ResultSet(dir / "new", at_once).stage("walls.vtu"), adit::Cancelled);
  CHECK_FALSE(fs::exists(dir / "new"));
}

TEST_CASE("a result set whose commit fails leaves no summary that would call it complete") {
  const fs::path dir = fresh_folder("fail");
  write((dir / "summary.json").string(), "old summary");
  fs::create_directories(dir / "box.vti" / "in_the_way");
  adit::SilentProgress progress;
  adit::core::ResultSet set(dir, progress);
  write(set.stage("box.vti"), "new box");
  CHECK_THROWS_WITH(set.commit("summary.json", "new"),
                    Catch::Contains("box.vti") && Catch::Contains("cannot replace"));
  CHECK_FALSE(fs::exists(dir / "summary.json"));
}

TEST_CASE("staging folders of killed runs are removed by the next run, live ones are kept") {
  const fs::path dir = fresh_folder("stale");
  // A pid that is not running: a child that has already exited and been reaped.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale =
      dir / (std::string(adit::core::ResultSet::kStagingPrefix) + std::to_string(dead) + "-1");
  const fs::path live =
      dir / (std::string(adit::core::ResultSet::kStagingPrefix) + std::to_string(getppid()) + "-1");
  fs::create_directories(stale);
  write((stale / "walls.vtu").string(), "half written");
  fs::create_directories(live);
  adit::SilentProgress progress;
  { adit::core::ResultSet set(dir, progress); }
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
}
