// Kept results in the App (no window): Analysis > Run keeps them beside the
// model; opening the model again brings results and solution back without a
// solve, the same values to the digit; after the material is edited on disk
// they are reported stale and not shown.
#include "app_test_home.h"
#include "gui/app.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

std::vector<double> wall_sigma1(const App& app) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, "results");
  REQUIRE(id != core::kNoEntity);
  const auto& results = std::get<core::DatasetData>(app.document.at(id).data);
  REQUIRE_FALSE(results.surfaces.empty());
  return results.surfaces.front().point_fields.find("sigma1")->values;
}

bool logged(const App& app, const std::string& part) {
  for (const LogLine& line : app.log.lines())
    if (line.text.find(part) != std::string::npos) return true;
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("Analysis > Run keeps results and the model opens with them, stale ones are reported", "[gui][kept]") {
  const fs::path home = test::fresh_app_home("gui_kept_results_home");
  setenv("ADIT_KEPT_RESULTS", "on", 1);  // off in the suite (tests/CMakeLists.txt)
  const fs::path model = home / "sphere.adit";
  fs::create_directories(home / "surfaces");
  fs::copy_file(fs::path(ADIT_SOURCE_DIR) / "assets/examples/sphere.adit", model);
  fs::copy_file(fs::path(ADIT_SOURCE_DIR) / "assets/examples/surfaces/sphere.obj", home / "surfaces/sphere.obj");

  std::vector<double> solved;
  {
    App app(test::quiet_options());
    app.open(model.string());
    app.worker.wait();
    CHECK_FALSE(app.has_solution());
    app.run_analysis();
    app.worker.wait();
    REQUIRE(app.has_solution());
    CHECK(logged(app, "results kept in " + (home / "sphere.adit.results").string()));
    solved = wall_sigma1(app);
  }
  REQUIRE(fs::exists(home / "sphere.adit.results/kept.json"));
  {
    App app(test::quiet_options());
    app.open(model.string());
    app.worker.wait();
    REQUIRE(app.has_solution());  // no Analysis > Run
    CHECK(logged(app, "using results from"));
    CHECK_FALSE(logged(app, "analysis:"));
    CHECK(wall_sigma1(app) == solved);
    CHECK_FALSE(app.dirty());  // opening results is no edit
  }
  std::string text = slurp(model);
  text.replace(text.find("50000.0"), 7, "30000.0");
  std::ofstream(model) << text;
  {
    App app(test::quiet_options());
    app.open(model.string());
    app.worker.wait();
    CHECK_FALSE(app.has_solution());
    CHECK(app.document.find_by_name(core::EntityKind::Dataset, "results") == core::kNoEntity);
    CHECK(logged(app, "are stale: the material changed"));
  }
  unsetenv("ADIT_KEPT_RESULTS");
}
