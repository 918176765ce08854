// The command line with deliberately faulty plugins on ADIT_PLUGIN_PATH
// (tests/host/core/plugins/fixtures): libraries that crash or throw while
// loading are listed as refused and harm nothing else; a criterion or a
// visualizer that crashes at work is named with exit code 70; a criterion
// that never returns still lets Ctrl+C end the program with 130 at once.
#include "run_adit.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

using adit::test::run_adit;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kFaulty = ADIT_FAULTY_FIXTURE_DIR;
const std::string kRuntimePlugin = kFaulty + "/faulty_runtime_plugin.so";

// A fresh folder per test case (CTest runs them at once), with the probe
// cache of its own inside.
struct Workspace {
  fs::path path;
  Workspace() {
    std::string pattern = (fs::temp_directory_path() / "adit-faulty-cli-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path = pattern;
  }
  ~Workspace() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string environment() const { return "XDG_CACHE_HOME='" + (path / "cache").string() + "'"; }
  // The model of tests/host/cli/strength_cli with the given criterion.
  std::string model(const std::string& criterion, const std::string& parameters = "{}") const {
    const fs::path file = path / (criterion + ".adit");
    std::ofstream(file) << R"({
  "format": "adit-model", "version": 1,
  "material": {"E": 50000.0, "nu": 0.25,
    "criterion": {"plugin": ")"
                        << criterion << R"(", "parameters": )" << parameters
                        << R"(}},
  "field_stress": {"sxx": 30, "syy": 20, "szz": 15, "sxy": 0, "syz": 0, "szx": 0},
  "excavations": [{"name": "sphere", "surface": ")" ADIT_SOURCE_DIR
                           R"(/assets/examples/surfaces/icosphere_2.obj"}],
  "grids": [{"name": "box", "origin": [-2.5, -2.5, -2.5], "size": [5, 5, 5], "cells": [4, 4, 4]}],
  "analysis": {"strength_factor": "stress_ratio"}
})";
    return file.string();
  }
};

const json* library_named(const json& listing, const std::string& file_name) {
  for (const json& library : listing["libraries"])
    if (fs::path(library["path"].get<std::string>()).filename() == file_name) return &library;
  return nullptr;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kMohrCoulomb = "adit.failure_criterion.mohr_coulomb";
const std::string kMohrCoulombParameters = R"({"cohesion": 10.0, "friction_angle": 30.0})";

}  // namespace

TEST_CASE(
    "adit plugins lists libraries that crash or throw while loading as refused, and the good "
    "ones") {
  Workspace work;
  const auto run =
      run_adit("plugins --json", kFaulty + ":" + ADIT_FIXTURE_PLUGIN_DIR, work.environment());
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json listing = json::parse(run.out);
  for (const char* crashing : {"crashing_id_plugin.so", "crashing_register_plugin.so"}) {
    const json* entry = library_named(listing, crashing);
    REQUIRE(entry);
    CHECK((*entry)["loaded"] == false);
    CHECK((*entry)["reason"] == "crashed in the probe: signal 11 (Segmentation fault)");
  }
  const json* throwing = library_named(listing, "throwing_id_plugin.so");
  REQUIRE(throwing);
  CHECK((*throwing)["reason"] == "creating importer #1 failed: id failed on purpose");
  const json* good = library_named(listing, "good_plugin.so");
  REQUIRE(good);
  CHECK((*good)["loaded"] == true);
  const json* mohr_coulomb = library_named(listing, "mohr_coulomb.so");
  REQUIRE(mohr_coulomb);
  CHECK((*mohr_coulomb)["loaded"] == true);

  const auto text = run_adit("plugins", kFaulty, work.environment());
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("crashed in the probe: signal 11 (Segmentation fault)"));
  CHECK_THAT(text.out, Catch::Contains("test.failure_criterion.hanging"));
}

TEST_CASE("adit solve with a good criterion works with faulty libraries on the plugin path") {
  Workspace work;
  const std::string out = (work.path / "out").string();
  const auto run = run_adit(
      "solve '" + work.model(kMohrCoulomb, kMohrCoulombParameters) + "' --out '" + out + "'",
      kFaulty, work.environment());
  INFO(run.err);
  CHECK(run.exit_code == 0);
  CHECK(fs::exists(fs::path(out) / "summary.json"));
  CHECK_THAT(run.out, Catch::Contains("strength factor by " + kMohrCoulomb));
}

TEST_CASE("adit solve with a criterion that crashes names it and exits 70, writing no results") {
  Workspace work;
  const std::string out = (work.path / "out").string();
  const auto run =
      run_adit("solve '" + work.model("test.failure_criterion.crashing") + "' --out '" + out + "'",
               kFaulty, work.environment());
  CHECK(run.exit_code == 70);
  CHECK_THAT(run.err,
             Catch::Contains("adit: plugin 'test.failure_criterion.crashing' (" + kRuntimePlugin +
                             ") crashed in sigma1_at_failure (signal 11, Segmentation fault)"));
  CHECK_FALSE(fs::exists(fs::path(out) / "summary.json"));
}

TEST_CASE("adit viz with a visualizer that crashes names it and exits 70") {
  Workspace work;
  const std::string results = (work.path / "results").string();
  const auto solved = run_adit(
      "solve '" + work.model(kMohrCoulomb, kMohrCoulombParameters) + "' --out '" + results + "'",
      kFaulty, work.environment());
  REQUIRE(solved.exit_code == 0);
  const std::string picture = (work.path / "layer.vtp").string();
  const auto run =
      run_adit("viz test.visualizer.crashing --input '" + results + "' -o '" + picture + "'",
               kFaulty, work.environment());
  CHECK(run.exit_code == 70);
  CHECK_THAT(run.err, Catch::Contains("adit: plugin 'test.visualizer.crashing' (" + kRuntimePlugin +
                                      ") crashed in build (signal 11, Segmentation fault)"));
  CHECK_FALSE(fs::exists(picture));
}

namespace {

// `adit solve` of the hanging criterion's model, started in the
// background; stopped with SIGINT(s) once it hangs in the criterion.
struct HangingSolve {
  Workspace work;
  fs::path err = work.path / "err.txt";
  fs::path out = work.path / "out";
  pid_t pid = -1;

  HangingSolve() {
    const std::string model = work.model("test.failure_criterion.hanging");
    pid = ::fork();
    if (pid == 0) {
      const std::string command =
          work.environment() + " XDG_DATA_HOME=/nonexistent ADIT_PLUGIN_PATH='" + kFaulty +
          "' exec '" ADIT_BINARY_DIR "/bin/adit' solve '" + model + "' --out '" + out.string() +
          "' >/dev/null 2>'" + err.string() + "' </dev/null";
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~HangingSolve() {
    if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  // Waits (at most 60 s) until the stresses are evaluated: the criterion is next.
  bool wait_for_the_criterion() const {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < give_up) {
      if (slurp(err).find("evaluating stresses in the rock 100%") != std::string::npos) {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  // The exit code, or -1 when it has not ended within `limit` (it is then killed).
  int wait_for_exit(std::chrono::milliseconds limit, double* seconds) {
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < limit) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
};

}  // namespace

TEST_CASE("Ctrl+C ends adit solve with 130 within 2 s when the criterion never returns") {
  HangingSolve solve;
  REQUIRE(solve.wait_for_the_criterion());
  ::kill(solve.pid, SIGINT);
  double seconds = 0.0;
  const int code = solve.wait_for_exit(std::chrono::seconds(5), &seconds);
  INFO(slurp(solve.err));
  CHECK(code == 130);
  CHECK(seconds < 2.0);
  CHECK(seconds > 0.8);  // the work had its second to return
  CHECK_THAT(slurp(solve.err),
             Catch::Contains("adit: stopped on Ctrl+C; plugin 'test.failure_criterion.hanging' (" +
                             kRuntimePlugin + ") did not return from sigma1_at_failure"));
  CHECK_FALSE(fs::exists(solve.out / "summary.json"));
}

TEST_CASE("a second Ctrl+C ends adit solve at once when the criterion never returns") {
  HangingSolve solve;
  REQUIRE(solve.wait_for_the_criterion());
  ::kill(solve.pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(solve.pid, SIGINT);
  double seconds = 0.0;
  const int code = solve.wait_for_exit(std::chrono::seconds(5), &seconds);
  CHECK(code == 130);
  CHECK(seconds < 0.5);
  CHECK_THAT(slurp(solve.err), Catch::Contains("did not return from sigma1_at_failure"));
}

namespace {

// Processor seconds the process has used (/proc/PID/stat: utime + stime).
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t end_of_name = text.rfind(')');
  if (end_of_name == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(end_of_name + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int n = 3; fields >> field; ++n) {
    if (n == 14) utime = std::stoull(field);
    if (n == 15) {
      stime = std::stoull(field);
      break;
    }
  }
  return double(utime + stime) / double(::sysconf(_SC_CLK_TCK));
}

}  // namespace

TEST_CASE("Ctrl+C ends adit viz with 130 within 2 s when the visualizer never returns") {
  Workspace work;
  const std::string results = (work.path / "results").string();
  REQUIRE(run_adit("solve '" + work.model(kMohrCoulomb, kMohrCoulombParameters) + "' --out '" + results + "'", kFaulty,
                   work.environment())
              .exit_code == 0);
  const fs::path err = work.path / "err.txt", picture = work.path / "layer.vtp";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string command = work.environment() + " XDG_DATA_HOME=/nonexistent ADIT_PLUGIN_PATH='" + kFaulty +
                                "' exec '" ADIT_BINARY_DIR "/bin/adit' viz test.visualizer.hanging --input '" +
                                results + "' -o '" + picture.string() + "' >/dev/null 2>'" + err.string() +
                                "' </dev/null";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Reading the results takes a fraction of a second of processor time;
  // past 1.5 s it spins in the visualizer's build.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cpu_seconds(pid) < 1.5 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGINT);
  const auto sent = std::chrono::steady_clock::now();
  int status = 0;
  bool ended = false;
  while (std::chrono::steady_clock::now() - sent < std::chrono::seconds(5)) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ended = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  if (!ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  INFO(slurp(err));
  REQUIRE(ended);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(seconds < 2.0);
  CHECK_THAT(slurp(err), Catch::Contains("adit: stopped on Ctrl+C; plugin 'test.visualizer.hanging' (" +
                                         kRuntimePlugin + ") did not return from build"));
  CHECK_FALSE(fs::exists(picture));
}
