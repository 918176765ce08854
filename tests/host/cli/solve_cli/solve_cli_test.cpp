// `adit solve` and `adit probe` end to end: a sphere model written here
// (OBJ surface + .adit file), solved by the real executable and plugins.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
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

const std::string kAdit = std::string(ADIT_BINARY_DIR) + "/bin/adit";

int run(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Icosahedron subdivided once (42 nodes) of radius 1, as an OBJ file.
void write_sphere_obj(const fs::path& path) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (mid.count(key)) return mid[key];
    v.push_back({v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2]});
    return mid[key] = static_cast<int>(v.size() - 1);
  };
  std::vector<std::array<int, 3>> next;
  for (const auto& tri : f) {
    const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
    next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
  }
  std::ofstream out(path);
  out.precision(17);
  for (auto p : v) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    out << "v " << p[0] / n << ' ' << p[1] / n << ' ' << p[2] / n << "\n";
  }
  for (const auto& tri : next) out << "f " << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << "\n";
}

fs::path make_model_folder(const std::string& leaf) {
  const fs::path dir = fs::path(ADIT_BINARY_DIR) / "tests" / ("solve_cli_" + leaf);
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_sphere_obj(dir / "sphere.obj");
  std::ofstream(dir / "model.adit") << R"({
  "format": "adit-model", "version": 1,
  "units": {"length": "m", "stress": "MPa"},
  "axes": {"x": "east", "y": "north", "z": "up"},
  "material": {"E": 50000.0, "nu": 0.25},
  "field_stress": {"sxx": 10, "syy": 10, "szz": 10, "sxy": 0, "syz": 0, "szx": 0},
  "excavations": [{"name": "sphere", "surface": "sphere.obj"}],
  "grids": [{"name": "box", "origin": [-2, -2, -2], "size": [4, 4, 4], "cells": [4, 4, 4]}]
})";
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_CASE("adit solve writes walls.vtu, one .vti per grid and summary.json") {
  const fs::path dir = make_model_folder("solve");
  REQUIRE(run(kAdit + " solve " + (dir / "model.adit").string() + " --out " + (dir / "out").string() +
              " --threads 2") == 0);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  CHECK(summary.at("nodes") == 42);
  CHECK(summary.at("elements") == 80);
  CHECK(summary.at("residual").get<double>() < 1e-8);
  CHECK(summary.at("peak_memory_mb").get<double>() > 0);
  const std::string walls = slurp(dir / "out" / "walls.vtu");
  for (const char* name : {"displacement", "stress", "sigma1", "sigma2", "sigma3", "sigma1_direction"})
    CHECK(walls.find(std::string("Name=\"") + name + "\"") != std::string::npos);
  // No failure criterion in the model: no strength factor anywhere.
  CHECK(summary.at("strength_factor").is_null());
  CHECK(walls.find("strength_factor") == std::string::npos);
  const std::string grid = slurp(dir / "out" / "box.vti");
  CHECK(grid.find("WholeExtent=\"0 4 0 4 0 4\"") != std::string::npos);
  CHECK(grid.find("Name=\"inside_opening\"") != std::string::npos);
  CHECK(grid.find("Name=\"vtkGhostType\"") != std::string::npos);
  CHECK(grid.find("strength_factor") == std::string::npos);
}

TEST_CASE("adit probe writes the stress at listed points, compression positive") {
  const fs::path dir = make_model_folder("probe");
  std::ofstream(dir / "points.csv") << "x,y,z\n0,0,0\n30,0,0\n";
  REQUIRE(run(kAdit + " probe " + (dir / "model.adit").string() + " --points " + (dir / "points.csv").string() +
              " -o " + (dir / "out.csv").string() + " --set field_stress.szz=20") == 0);
  std::istringstream lines(slurp(dir / "out.csv"));
  std::string header, centre, far;
  std::getline(lines, header);
  std::getline(lines, centre);
  std::getline(lines, far);
  CHECK(header == "x,y,z,sxx,syy,szz,sxy,syz,szx,s1,s2,s3,ux,uy,uz,inside");
  CHECK(centre.substr(centre.size() - 2) == ",1");  // inside the opening
  std::vector<double> v;
  std::stringstream cells(far);
  for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
  REQUIRE(v.size() == 16);
  // 30 radii away the perturbation is (1/30)^3 ~ 4e-5 of the far field.
  CHECK(v[3] == Approx(10).epsilon(1e-3));
  CHECK(v[5] == Approx(20).epsilon(1e-3));  // the --set override took effect
  CHECK(v[9] == Approx(20).epsilon(1e-3));  // s1
  CHECK(v[15] == 0);
}

TEST_CASE("adit solve reports bad usage and invalid models with their exit codes") {
  const fs::path dir = make_model_folder("errors");
  CHECK(run(kAdit + " solve " + (dir / "model.adit").string()) == 2);  // no --out
  CHECK(run(kAdit + " solve " + (dir / "missing.adit").string() + " --out " + (dir / "x").string()) == 2);
  CHECK(run(kAdit + " solve " + (dir / "model.adit").string() + " --out " + (dir / "x").string() +
            " --set material.nu=0.7") == 1);
  CHECK_FALSE(fs::exists(dir / "x"));
}

// summary.json marks a complete result set: a run that fails while writing
// leaves no summary, never the previous run's beside half-replaced files.
TEST_CASE("a solve that fails while writing leaves no stale summary.json") {
  const fs::path dir = make_model_folder("stale_summary");
  fs::create_directories(dir / "out" / "box.vti");  // a folder where the grid file goes
  std::ofstream(dir / "out" / "box.vti" / "keep") << "x";
  std::ofstream(dir / "out" / "summary.json") << "{\"from\": \"the run before\"}";
  CHECK(run(kAdit + " solve " + (dir / "model.adit").string() + " --out " + (dir / "out").string()) == 1);
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir / "out" / "box.vti");
  REQUIRE(run(kAdit + " solve " + (dir / "model.adit").string() + " --out " + (dir / "out").string()) == 0);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  CHECK(summary.at("files").size() == 2);
  // The result files describe the run.
  const std::string walls = slurp(dir / "out" / "walls.vtu");
  for (const char* item : {"model_name", "far_field_stress", "solver", "stress_unit", "sign_convention"})
    CHECK(walls.find(std::string("Name=\"") + item + "\"") != std::string::npos);
}

// Runs a command; its standard error in *err.
int run_capturing(const std::string& command, const fs::path& err_file, std::string& err) {
  const int status = std::system((command + " > /dev/null 2> '" + err_file.string() + "'").c_str());
  err = slurp(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The sphere with one face removed (a leaky mesh) and one with a flipped face:
// each solves to plausible-looking wrong stresses, so every command that
// solves refuses them, naming the defect, unless told --force.
TEST_CASE("commands that solve refuse a defective mesh naming the defect, and --force solves it") {
  const fs::path dir = make_model_folder("defective");
  const std::string sphere = slurp(dir / "sphere.obj");
  std::ofstream(dir / "leaky.obj") << sphere.substr(0, sphere.rfind("f "));
  const std::size_t last_face = sphere.rfind("f ");
  std::istringstream face(sphere.substr(last_face + 2));
  int a = 0, b = 0, c = 0;
  face >> a >> b >> c;
  std::ofstream(dir / "flipped.obj") << sphere.substr(0, last_face) << "f " << a << ' ' << c << ' ' << b << "\n";
  const std::string model = slurp(dir / "model.adit");
  for (const char* mesh : {"leaky", "flipped"}) {
    INFO(mesh);
    std::string text = model;
    text.replace(text.find("sphere.obj"), 10, std::string(mesh) + ".obj");
    const fs::path path = dir / (std::string(mesh) + ".adit");
    std::ofstream(path) << text;
    const fs::path err = dir / "stderr.txt";
    std::string message;
    CHECK(run_capturing(kAdit + " solve '" + path.string() + "' --out '" + (dir / "out").string() + "'", err,
                        message) == 1);
    CHECK(message.find("not fit to solve") != std::string::npos);
    CHECK(message.find(std::string(mesh) == "leaky" ? "hole of 3 edges" : "3 inconsistently oriented edges") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
    std::ofstream(dir / "points.csv") << "x,y,z\n3,0,0\n";
    CHECK(run_capturing(kAdit + " probe '" + path.string() + "' --points '" + (dir / "points.csv").string() +
                            "' -o '" + (dir / "probe.csv").string() + "'",
                        err, message) == 1);
    CHECK(message.find("not fit to solve") != std::string::npos);
    CHECK(run_capturing(kAdit + " render '" + path.string() + "' -o '" + (dir / "pic.png").string() +
                            "' --layer adit.visualizer.wall_contours",
                        err, message) == 1);
    CHECK(message.find("not fit to solve") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "pic.png"));
    // Deliberately: solved, with the defects repeated as warnings.
    CHECK(run_capturing(kAdit + " solve '" + path.string() + "' --out '" + (dir / "out").string() + "' --force", err,
                        message) == 0);
    CHECK(message.find("warning: solving a defective mesh as asked") != std::string::npos);
    CHECK(fs::exists(dir / "out" / "summary.json"));
    fs::remove_all(dir / "out");
  }
}

}  // namespace

// A grid of 900^3 points (about 370 GB of results) is refused before the
// solve, with the estimate and what to change, and its own exit code (3, not
// "invalid input"); nothing is written.
TEST_CASE("a grid too large for memory is refused before solving with exit code 3") {
  const fs::path dir = make_model_folder("huge_grid");
  std::string model = slurp(dir / "model.adit");
  model.replace(model.find("\"cells\": [4, 4, 4]"), 18, "\"cells\": [899, 899, 899]");
  std::ofstream(dir / "huge.adit") << model;
  const fs::path err = dir / "stderr.txt";
  std::string message;
  const std::string huge = "'" + (dir / "huge.adit").string() + "'";
  CHECK(run_capturing(kAdit + " solve " + huge + " --out '" + (dir / "out").string() + "'", err, message) == 3);
  CHECK(message.find("not enough memory") != std::string::npos);
  CHECK(message.find("grid 'box' with 900 x 900 x 900 points") != std::string::npos);
  CHECK(message.find("available") != std::string::npos);
  CHECK(message.find("fewer cells") != std::string::npos);
  CHECK(message.find("solved") == std::string::npos);  // refused before the solve
  CHECK_FALSE(fs::exists(dir / "out"));
  // probe evaluates its points, not the grids: the same model is not refused.
  std::ofstream(dir / "points.csv") << "x,y,z\n3,0,0\n";
  CHECK(run_capturing(kAdit + " probe " + huge + " --points '" + (dir / "points.csv").string() + "' -o '" +
                          (dir / "probe.csv").string() + "'",
                      err, message) == 0);
}

// Linux file names are bytes, not necessarily UTF-8. Every command that
// reports a path as JSON must still work (showing such bytes as U+FFFD),
// and the analysis must not fail at the end.
TEST_CASE("file names that are not UTF-8 are reported and solved, not failed on") {
  const fs::path dir = make_model_folder("not_utf8");
  const std::string odd = "sph\xff\xfe" "ere";  // two bytes that are never UTF-8
  // A model file is UTF-8 JSON, so it names its surface in UTF-8; its own
  // name and the surface checked alone need not be.
  fs::copy_file(dir / "sphere.obj", dir / (odd + ".obj"));
  fs::copy_file(dir / "model.adit", dir / (odd + ".adit"));
  const std::string model_arg = "'" + (dir / (odd + ".adit")).string() + "'";
  const std::string surface_arg = "'" + (dir / (odd + ".obj")).string() + "'";
  const fs::path out = dir / "out.json", err = dir / "err.txt";
  for (const std::string& command : {kAdit + " check " + surface_arg + " --json", kAdit + " import " + surface_arg + " --json",
                                     kAdit + " validate " + model_arg + " --json"}) {
    INFO(command);
    const int status = std::system((command + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    INFO(slurp(err));
    const std::string text = slurp(out);
    CHECK(text.find("\xef\xbf\xbd") != std::string::npos);  // U+FFFD where the bytes were
    CHECK_NOTHROW(nlohmann::json::parse(text));
  }
  std::string message;
  REQUIRE(run_capturing(kAdit + " solve " + model_arg + " --out '" + (dir / "results").string() + "'", err, message) == 0);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "results" / "summary.json"));
  CHECK(summary.at("model").get<std::string>().find("\xef\xbf\xbd") != std::string::npos);
}

// The line query against Kirsch's sphere: a spherical opening of radius a
// under hydrostatic p has sigma_rr = p (1 - a^3/r^3) and sigma_tt = p (1 +
// a^3 / (2 r^3)). Along the x axis those are sxx and syy = szz. The bundled
// 642-node sphere (chord error about 1% of the radius) reproduces them
// within 2% of p from r = 1.25a outwards; points with r < 0.85a are inside.
TEST_CASE("adit probe --line samples a line and matches the analytic sphere") {
  const fs::path dir = make_model_folder("line");
  const std::string model = std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit";
  const fs::path csv = dir / "line.csv", err = dir / "err.txt";
  std::string message;
  REQUIRE(run_capturing(kAdit + " probe '" + model + "' --line 0,0,0,4,0,0 --samples 41 -o '" + csv.string() +
                            "' --set field_stress.sigma1.magnitude=20 --set field_stress.sigma3.magnitude=20",
                        err, message) == 0);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header.rfind("distance,x,y,z,sxx,syy,szz,", 0) == 0);
  const double p = 20.0;
  int rows = 0, inside = 0, compared = 0;
  std::string row;
  while (std::getline(in, row)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    const double d = std::stod(cells[0]), x = std::stod(cells[1]);
    CHECK(d == Approx(x).margin(1e-12));  // the distance from (0,0,0)
    if (x < 0.85) {
      CHECK(row.substr(row.size() - 2) == ",1");  // inside = 1
      CHECK(cells.size() == 17);
      CHECK(cells[4].empty());  // and no values
      ++inside;
      continue;
    }
    if (x < 1.25) continue;
    const double a3 = 1.0 / (x * x * x);
    CHECK(std::stod(cells[4]) == Approx(p * (1 - a3)).margin(0.02 * p));
    CHECK(std::stod(cells[5]) == Approx(p * (1 + a3 / 2)).margin(0.02 * p));
    CHECK(std::stod(cells[6]) == Approx(p * (1 + a3 / 2)).margin(0.02 * p));
    ++compared;
  }
  CHECK(rows == 41);
  CHECK(inside == 9);    // x = 0, 0.1, ..., 0.8
  CHECK(compared == 28);  // x = 1.3 ... 4.0
  // Bad lines are usage errors.
  CHECK(run(kAdit + " probe '" + model + "' --line 0,0,0,4,0 -o x.csv") == 2);
  CHECK(run(kAdit + " probe '" + model + "' --line 0,0,0,4,0,0 --samples 1 -o x.csv") == 2);
  CHECK(run(kAdit + " probe '" + model + "' --line 1,1,1,1,1,1 -o x.csv") == 2);
}

namespace {

double seconds_of(const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

// What the run's exit may take beyond a bare start-up's: 50 ms, but under
// AddressSanitizer the exit's leak check scans the whole heap of a solve
// (about 60 ms more than after --help in the sanitized suite).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kExitSlack = 0.5;
#else
constexpr double kExitSlack = 0.05;
#endif

TEST_CASE("adit solve reports the whole wait and its parts, which add up to it") {
  const fs::path dir = make_model_folder("timing");
  const fs::path log = dir / "stdout.txt";
  // Start-up and exit of the program alone, without any work.
  const double startup = seconds_of(kAdit + " --help > /dev/null 2>&1");
  const double wall = seconds_of(kAdit + " solve " + (dir / "model.adit").string() + " --out " +
                                 (dir / "out").string() + " > " + log.string() + " 2>/dev/null");
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  const double total = summary.at("total_seconds").get<double>();
  std::map<std::string, double> parts;
  double sum = 0;
  for (const auto& part : summary.at("timing")) {
    parts[part.at("name").get<std::string>()] = part.at("seconds").get<double>();
    sum += part.at("seconds").get<double>();
    CHECK(part.at("seconds").get<double>() >= 0);
  }
  for (const char* name : {"loading", "mesh check", "solve", "wall stresses", "grids", "writing"}) {
    INFO(name);
    CHECK(parts.count(name) == 1);
  }
  CHECK(sum == Approx(total).epsilon(1e-9));
  // The whole wait: all of the run but the program's start-up and exit.
  INFO("wall " << wall << " s, start-up " << startup << " s, reported " << total << " s");
  CHECK(total >= wall - startup - kExitSlack);
  CHECK(total <= wall);
  // The last line says the same, its parts adding up to its total to rounding.
  std::istringstream lines(slurp(log));
  std::string line, time_line;
  while (std::getline(lines, line))
    if (line.rfind("time: ", 0) == 0) time_line = line;
  REQUIRE(!time_line.empty());
  const std::size_t colon = time_line.find(" in all: ");
  REQUIRE(colon != std::string::npos);
  const double shown_total = std::stod(time_line.substr(6));
  CHECK(shown_total == Approx(total).margin(0.005));
  double shown_sum = 0;
  int shown_parts = 0;
  std::istringstream items(time_line.substr(colon + 9));
  for (std::string item; std::getline(items, item, ',');) {
    const std::size_t s = item.rfind(" s");
    const std::size_t space = item.rfind(' ', s - 1);
    shown_sum += std::stod(item.substr(space + 1, s - space - 1));
    ++shown_parts;
  }
  CHECK(shown_parts == static_cast<int>(parts.size()));
  CHECK(shown_sum == Approx(shown_total).margin(0.005 * (shown_parts + 1)));
}
