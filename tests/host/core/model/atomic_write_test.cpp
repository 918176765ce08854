#include "core/model/atomic_write.h"

#include "temp_folder.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>

#include <sys/wait.h>
#include <unistd.h>

using adit::Error;
using adit::core::atomic_write;
using namespace adit::test;

namespace {
std::size_t file_count(const std::filesystem::path& folder) {
  std::size_t n = 0;
  for (auto it = std::filesystem::directory_iterator(folder);
       it != std::filesystem::directory_iterator(); ++it)
    ++n;
  return n;
}
}  // namespace

TEST_CASE("atomic_write creates and replaces a file", "[atomic_write]") {
  TempFolder folder;
  const std::string path = folder.file("model.adit");
  atomic_write(path, "first");
  CHECK(read_text(path) == "first");
  const std::string big(3 << 20, 'x');  // several write() calls' worth
  atomic_write(path, big);
  CHECK(read_text(path) == big);
  CHECK(file_count(folder.path()) == 1);  // no temporary left behind
}

TEST_CASE("a failure before the rename leaves the old file intact", "[atomic_write]") {
  TempFolder folder;
  const std::string path = folder.file("model.adit");
  atomic_write(path, "old contents");
  bool reached = false;
  CHECK_THROWS_AS(atomic_write(path, "new contents",
                               [&] {
                                 reached = true;
                                 throw Error("simulated crash before rename");
                               }),
                  Error);
  CHECK(reached);
  CHECK(read_text(path) == "old contents");
  CHECK(file_count(folder.path()) == 1);
}

TEST_CASE("a failing rename leaves the target and no temporary", "[atomic_write]") {
  TempFolder folder;
  // A non-empty directory cannot be replaced by a file: rename fails.
  const std::string target = folder.file("taken");
  write_text(folder.file("taken/inside.txt"), "keep");
  try {
    atomic_write(target, "bytes");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(target) != std::string::npos);
  }
  CHECK(read_text(folder.file("taken/inside.txt")) == "keep");
  CHECK(file_count(folder.path()) == 1);
}

TEST_CASE("an unwritable folder is reported with the path", "[atomic_write]") {
  TempFolder folder;
  const std::string path = folder.file("no/such/folder/model.adit");
  try {
    atomic_write(path, "bytes");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
  // /proc refuses new files even to root.
  CHECK_THROWS_AS(atomic_write("/proc/adit-model-test.adit", "bytes"), Error);
}

TEST_CASE("a replaced file keeps its permissions", "[atomic_write]") {
  TempFolder folder;
  const std::string path = folder.file("private.adit");
  atomic_write(path, "one");
  std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  atomic_write(path, "two");
  CHECK(read_text(path) == "two");
  CHECK(std::filesystem::status(path).permissions() ==
        (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
}

TEST_CASE("the next save removes temporaries a killed save left, and no one else's", "[atomic_write]") {
  TempFolder folder;
  const std::string path = folder.file("model.adit");
  atomic_write(path, "old");
  // A writer killed mid-save: a child process writes a temporary of this
  // file by the same code and dies (kill -9 leaves no chance to clean up).
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    atomic_write(path, "new", [] { ::raise(SIGKILL); });
    _exit(1);
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(file_count(folder.path()) == 2);  // the model and the dead writer's temporary
  // A temporary of a writer still running (this process) stays, and so does a
  // dead writer's temporary of another file.
  const std::string live = folder.file(".model.adit." + std::to_string(::getpid()) + "-0000abcd.tmp");
  const std::string other = folder.file(".other.adit." + std::to_string(child) + "-0000abcd.tmp");
  write_text(live, "being written");
  write_text(other, "not ours");
  atomic_write(path, "newer");
  CHECK(read_text(path) == "newer");
  CHECK(std::filesystem::exists(live));
  CHECK(std::filesystem::exists(other));
  CHECK(file_count(folder.path()) == 3);
}
