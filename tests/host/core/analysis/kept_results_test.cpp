// Kept results in the core (core/analysis/kept_results.h) with the real BEM
// plugin: the fingerprint changes with each input that changes the solution
// and with nothing else; kept results reopen to the same stresses through
// the plugin boundary, follow a new far field by superposition (grids
// evaluated again), and the record's checks refuse a tampered file.
#include "core/analysis/kept_results.h"
#include "core/analysis/results_fingerprint.h"

#include "core/plugins/plugin_registry.h"

#include <adit/solution_store.h>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace adit;
using namespace adit::core;
namespace fs = std::filesystem;

namespace {

// A cube of side 2 in 12 triangles, wound so the normals point into the rock.
TriangleSurface cube() {
  TriangleSurface s;
  s.name = "cube";
  for (int i = 0; i < 8; ++i)
    s.vertices.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  s.triangles = {{0, 3, 1}, {0, 2, 3}, {4, 7, 6}, {4, 5, 7}, {0, 5, 4}, {0, 1, 5},
                 {2, 7, 3}, {2, 6, 7}, {0, 6, 2}, {0, 4, 6}, {1, 7, 5}, {1, 3, 7}};
  return s;
}

AnalysisRequest cube_request() {
  AnalysisRequest request;
  request.problem.excavations = {cube()};
  request.problem.material = {40000, 0.25};
  request.problem.field_stress.stress = {10, 20, 30, 0, 0, 0};
  Grid3D grid;
  grid.name = "line";
  grid.origin = {2, 0, 0};
  grid.spacing = {1, 1, 1};
  grid.dims = {4, 1, 1};
  grid.mask.assign(4, 0);
  request.grids = {grid};
  return request;
}

fs::path temp_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("adit-kept-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

const PluginRegistry& registry() {
  static PluginRegistry loaded({ADIT_BUILD_PLUGIN_DIR});
  static const bool scanned = (loaded.rescan(), true);
  (void)scanned;
  return loaded;
}

}  // namespace

TEST_CASE("the results fingerprint follows the inputs that change the solution, and only those") {
  const AnalysisRequest base = cube_request();
  const ResultsFingerprint f0 = results_fingerprint(base, registry());
  CHECK(f0.plugin.rfind("adit.bem_solver ", 0) == 0);

  AnalysisRequest moved = base;
  moved.problem.excavations[0].vertices[0].x += 1e-9;
  CHECK(results_fingerprint(moved, registry()).changes_since(f0) ==
        std::vector<std::string>{"the meshes"});
  AnalysisRequest softer = base;
  softer.problem.material.E = 30000;
  CHECK(results_fingerprint(softer, registry()).changes_since(f0) ==
        std::vector<std::string>{"the material"});
  AnalysisRequest tighter = base;
  tighter.solver_parameters.set("tolerance", 1e-7);
  CHECK(results_fingerprint(tighter, registry()).changes_since(f0) ==
        std::vector<std::string>{"the solver's parameters"});

  // Not parts: the far field (superposed), worker threads, the grids, and a
  // parameter given at its default.
  AnalysisRequest same = base;
  same.problem.field_stress.stress = {1, 2, 3, 4, 5, 6};
  same.solver_parameters.set("threads", 3LL);
  same.solver_parameters.set("tolerance", 1e-5);
  same.grids.clear();
  const ResultsFingerprint f1 = results_fingerprint(same, registry());
  CHECK(f1.changes_since(f0).empty());
  CHECK(f1.combined() == f0.combined());
}

TEST_CASE("kept results reopen to the same stresses and follow a new far field") {
  const fs::path folder = temp_folder("reopen");
  const AnalysisRequest request = cube_request();
  SilentProgress progress;
  const AnalysisRun run = run_analysis(registry(), request, nullptr, progress);
  REQUIRE(dynamic_cast<const StorableSolution*>(run.solved.solution.get()));
  REQUIRE(keep_results(folder, registry(), request, run.solved, run.results, progress).empty());

  KeptResults kept = open_kept_results(folder, registry(), request, nullptr, progress);
  REQUIRE(kept.state == KeptResults::State::Current);
  CHECK(kept.notes.empty());
  REQUIRE(kept.results.grids.size() == 1);
  CHECK(kept.results.grids[0].fields.find("sigma1")->values ==
        run.results.grids[0].fields.find("sigma1")->values);
  CHECK(kept.results.surfaces[0].point_fields.find("stress")->values ==
        run.results.surfaces[0].point_fields.find("stress")->values);
  const std::vector<Vec3> points = {{3, 0.5, 0.2}, {0, 0, 4}};
  const auto a = run.solved.solution->evaluate(points, progress),
             b = kept.solved.solution->evaluate(points, progress);
  for (std::size_t p = 0; p < points.size(); ++p) CHECK(a[p].stress == b[p].stress);

  // Twice the far field: linear elasticity doubles every stress.
  AnalysisRequest doubled = request;
  for (double& s : doubled.problem.field_stress.stress) s *= 2;
  KeptResults twice = open_kept_results(folder, registry(), doubled, nullptr, progress);
  REQUIRE(twice.state == KeptResults::State::Current);
  REQUIRE(twice.notes.size() == 1);
  CHECK(twice.notes[0] ==
        "grid 'line' evaluated again from the kept solution: the far field changed");
  const std::vector<double>& s1 = run.results.grids[0].fields.find("sigma1")->values;
  const std::vector<double>& s2 = twice.results.grids[0].fields.find("sigma1")->values;
  REQUIRE(s1.size() == s2.size());
  for (std::size_t i = 0; i < s1.size(); ++i) CHECK(s2[i] == Approx(2 * s1[i]).epsilon(1e-12));

  // Another material: stale, naming it.
  AnalysisRequest softer = request;
  softer.problem.material.E = 20000;
  const KeptResults stale = open_kept_results(folder, registry(), softer, nullptr, progress);
  CHECK(stale.state == KeptResults::State::Stale);
  CHECK_THAT(stale.message, Catch::Contains("the material changed"));

  // A grid file altered behind the record's back is evaluated again, not used.
  {
    std::fstream grid(folder / "grid-1.cbor", std::ios::in | std::ios::out | std::ios::binary);
    grid.seekp(40);
    grid.put('\x7f');
  }
  const KeptResults regridded = open_kept_results(folder, registry(), request, nullptr, progress);
  REQUIRE(regridded.state == KeptResults::State::Current);
  REQUIRE(regridded.notes.size() == 1);
  CHECK_THAT(regridded.notes[0], Catch::Contains("grid-1.cbor is damaged"));
  CHECK(regridded.results.grids[0].fields.find("sigma1")->values == s1);
  fs::remove_all(folder);
}
