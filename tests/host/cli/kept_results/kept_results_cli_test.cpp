// Kept results end to end (core/analysis/kept_results.h) with the real
// program and plugins on a sphere model: adit solve keeps them, probe,
// render and viz use them without a solve, an edit makes them stale (named),
// a far-field edit is followed by superposition, and a damaged folder is
// refused with a message and solved again.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Kept results are off in the suite (tests/CMakeLists.txt): on for this test.
const std::string kAdit = "ADIT_KEPT_RESULTS=on " + std::string(ADIT_BINARY_DIR) + "/bin/adit";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Run {
  int code = -1;
  std::string out, err;
};

Run run(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int status =
      std::system((command + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Icosahedron subdivided twice (162 nodes) of radius 1.
void write_sphere_obj(const fs::path& path) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      if (mid.count(key)) return mid[key];
      const auto p = v[a], q = v[b];
      std::array<double, 3> m = {p[0] + q[0], p[1] + q[1], p[2] + q[2]};
      const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for (double& c : m) c *= r / n;
      v.push_back(m);
      return mid[key] = static_cast<int>(v.size() - 1);
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c = midpoint(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    f = next;
  }
  std::ofstream out(path);
  out.precision(17);
  for (auto p : v) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    out << "v " << p[0] / n << ' ' << p[1] / n << ' ' << p[2] / n << "\n";
  }
  for (const auto& tri : f)
    out << "f " << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << "\n";
}

std::string model_text(double E, double szz) {
  return R"({
  "format": "adit-model", "version": 1,
  "units": {"length": "m", "stress": "MPa"},
  "axes": {"x": "east", "y": "north", "z": "up"},
  "material": {"E": )" +
         std::to_string(E) + R"(, "nu": 0.25},
  "field_stress": {"sxx": 10, "syy": 5, "szz": )" +
         std::to_string(szz) + R"(, "sxy": 0, "syz": 0, "szx": 0},
  "excavations": [{"name": "sphere", "surface": "sphere.obj"}],
  "grids": [{"name": "box", "origin": [-3, -3, -3], "size": [6, 6, 6], "cells": [6, 6, 6]}]
})";
}

// One folder per test case: CTest runs them in parallel.
fs::path make_model_folder(const std::string& leaf) {
  const fs::path dir = fs::path(ADIT_BINARY_DIR) / "tests" / ("kept_results_" + leaf);
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_sphere_obj(dir / "sphere.obj");
  std::ofstream(dir / "model.adit") << model_text(50000, 20);
  return dir;
}

std::string probe_line(const fs::path& dir, const std::string& extra = "") {
  return kAdit + " probe '" + (dir / "model.adit").string() +
         "' --line 1.5,0,0,3,0.5,0.2 --samples 7 -o '" + (dir / "probe.csv").string() + "'" + extra;
}

// The CSV's numbers, header dropped.
std::vector<double> csv_numbers(const fs::path& path) {
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) out.push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return out;
}

const fs::path kept(const fs::path& dir) {
  return dir / "model.adit.results";
}

TEST_CASE("adit solve keeps the results and probe, viz and render use them without solving") {
  const fs::path dir = make_model_folder("reuse");
  Run r = run(kAdit + " solve '" + (dir / "model.adit").string() + "' --out '" +
                  (dir / "out").string() + "'",
              dir);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(kept(dir) / "kept.json"));
  CHECK(fs::exists(kept(dir) / "solution.bin"));
  CHECK(fs::exists(kept(dir) / "grid-1.cbor"));
  const nlohmann::json record = nlohmann::json::parse(slurp(kept(dir) / "kept.json"));
  CHECK(record["fingerprint"]["solver"] == "adit.solver.bem");
  CHECK(has(record["fingerprint"]["plugin"].get<std::string>(), "adit.bem_solver "));

  r = run(probe_line(dir), dir);
  REQUIRE(r.code == 0);
  CHECK(has(r.err, "using results from " + kept(dir).string() + " (solved 20"));
  // The wait has a part for reading the kept results and none for a solve.
  CHECK(has(r.out, "reading results"));
  CHECK_FALSE(has(r.out, " solve "));
  const std::vector<double> reused = csv_numbers(dir / "probe.csv");

  r = run(probe_line(dir, " --no-cache"), dir);
  REQUIRE(r.code == 0);
  CHECK_FALSE(has(r.err, "using results"));
  CHECK(has(r.out, " solve "));
  // The restored solution is the solved one: the same numbers to the digit.
  CHECK(csv_numbers(dir / "probe.csv") == reused);

  r = run(kAdit + " viz adit.visualizer.cutting_plane --input '" + (dir / "model.adit").string() +
              "' --param field=sigma1 --param grid=box -o '" + (dir / "plane.vtp").string() + "'",
          dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "using results from"));

  r = run(kAdit + " render '" + (dir / "model.adit").string() + "' -o '" +
              (dir / "pic.png").string() +
              "' --width 320 --height 200 --layer adit.visualizer.wall_contours:field=sigma1",
          dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "using results from"));
  CHECK(has(r.out, "kept results of 162 nodes"));
  CHECK(fs::exists(dir / "pic.png"));
  fs::remove_all(dir);
}

TEST_CASE(
    "an edited model's kept results are reported stale and solved again, and a far field is "
    "superposed") {
  const fs::path dir = make_model_folder("stale");
  REQUIRE(run(kAdit + " solve '" + (dir / "model.adit").string() + "' --out '" +
                  (dir / "out").string() + "'",
              dir)
              .code == 0);
  std::ofstream(dir / "model.adit") << model_text(30000, 20);
  Run r = run(probe_line(dir), dir);
  REQUIRE(r.code == 0);
  CHECK(has(r.err, "are stale: the material changed since they were solved"));
  CHECK(has(r.err, "solving again"));
  CHECK(has(r.out, " solve "));

  // A new far field needs no solve: the kept solution follows it, and the
  // kept grid, evaluated for the old one, is evaluated again.
  std::ofstream(dir / "model.adit") << model_text(50000, 20);
  REQUIRE(run(kAdit + " solve '" + (dir / "model.adit").string() + "' --out '" +
                  (dir / "out").string() + "'",
              dir)
              .code == 0);
  std::ofstream(dir / "model.adit") << model_text(50000, 35);
  r = run(probe_line(dir), dir);
  REQUIRE(r.code == 0);
  CHECK(has(r.err, "using results from"));
  const std::vector<double> superposed = csv_numbers(dir / "probe.csv");
  REQUIRE(run(probe_line(dir, " --no-cache"), dir).code == 0);
  const std::vector<double> solved = csv_numbers(dir / "probe.csv");
  REQUIRE(superposed.size() == solved.size());
  for (std::size_t i = 0; i < solved.size(); ++i)
    if (!std::isnan(solved[i]))
      CHECK(superposed[i] == Approx(solved[i]).margin(1e-9).epsilon(1e-9));
  r = run(kAdit + " viz adit.visualizer.isosurface --input '" + (dir / "model.adit").string() +
              "' --param field=sigma1 --param grid=box --param values=25 -o '" +
              (dir / "iso.vtp").string() + "'",
          dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "grid 'box' evaluated again from the kept solution: the far field changed"));
  fs::remove_all(dir);
}

TEST_CASE("damaged kept results are refused with a message and solved again") {
  const fs::path dir = make_model_folder("damaged");
  const std::string solve = kAdit + " solve '" + (dir / "model.adit").string() + "' --out '" +
                            (dir / "out").string() + "'";
  REQUIRE(run(solve, dir).code == 0);
  const std::string solution = slurp(kept(dir) / "solution.bin");
  std::ofstream(kept(dir) / "solution.bin", std::ios::binary)
      << solution.substr(0, solution.size() / 3);
  Run r = run(probe_line(dir), dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "solution.bin is truncated or damaged"));
  CHECK(has(r.err, "solving again"));

  REQUIRE(run(solve, dir).code == 0);
  std::string flipped = slurp(kept(dir) / "solution.bin");
  flipped[flipped.size() / 2] = char(flipped[flipped.size() / 2] ^ 0x40);
  std::ofstream(kept(dir) / "solution.bin", std::ios::binary) << flipped;
  r = run(probe_line(dir), dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "solution.bin is damaged (its SHA-1"));

  std::ofstream(kept(dir) / "kept.json")
      << "{\"format\": \"adit kept results\", \"version\": 1, \"solved\"";
  r = run(probe_line(dir), dir);
  CHECK(r.code == 0);
  CHECK(has(r.err, "kept.json is not usable"));
  CHECK(has(r.out, " solve "));
  fs::remove_all(dir);
}

}  // namespace
