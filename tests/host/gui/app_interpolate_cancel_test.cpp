// Cancel pressed during Analysis > Interpolate (app.worker.cancel(), what
// the form's and the log panel's Cancel buttons call), in the App with the
// built plugins: a run big enough to be evaluating its grid when Cancel is
// pressed adds no dataset and no undo step, the log says it was cancelled,
// and the next run adds its grid as usual.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/script.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

// 200 points of f = x + 2y - z in a 100 m cube.
fs::path write_samples(const fs::path& dir) {
  const fs::path path = dir / "samples.csv";
  std::ofstream out(path);
  out << "x,y,z,f\n";
  unsigned state = 7;
  auto next = [&state] {
    state = state * 1103515245u + 12345u;
    return 100.0 * double((state >> 8) % 100000u) / 100000.0;
  };
  for (int n = 0; n < 200; ++n) {
    const double x = next(), y = next(), z = next();
    char row[120];
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g\n", x, y, z, x + 2 * y - z);
    out << row;
  }
  return path;
}

std::size_t log_lines_with(const App& app, const std::string& text) {
  std::size_t n = 0;
  for (const LogLine& line : app.log.lines()) n += line.text.find(text) != std::string::npos;
  return n;
}

}  // namespace

TEST_CASE("interpolate: Cancel while the grid is evaluated adds nothing, and the next run works",
          "[gui][interpolate]") {
  gui::test::fresh_app_home("gui_interpolate_cancel_home");
  App app(gui::test::quiet_options());
  REQUIRE(app.registry.find("adit.interpolator.inverse_distance"));
  const fs::path csv =
      write_samples(fs::path(ADIT_BINARY_DIR) / "tests" / "gui_interpolate_cancel_home");

  // One run first, so there is an undo step and a dataset to keep.
  const std::string small_grid = "0,0,0,100,100,100,8,8,8";
  run_script_line(app, "interpolate " + csv.string() +
                           " --field f --plugin adit.interpolator.delaunay_linear --grid " +
                           small_grid + " --as first");
  app.worker.wait();
  REQUIRE(app.interpolate.last_result == "first");
  const std::size_t datasets = app.document.ids(core::EntityKind::Dataset).size();
  const std::size_t layers = app.document.ids(core::EntityKind::VisualLayer).size();
  const int steps = app.undo_stack.count(), done = app.undo_stack.index();
  const std::string top = app.undo_stack.undo_text();
  REQUIRE(steps >= 1);

  // Every point weighed at each of 201^3 nodes: seconds of work, checked
  // for Cancel row by row.
  run_script_line(app,
                  "interpolate " + csv.string() +
                      " --field f --plugin adit.interpolator.inverse_distance --param neighbours=0"
                      " --grid 0,0,0,100,100,100,200,200,200 --as big");
  REQUIRE(app.worker.busy());
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (app.worker.stage() != "evaluating the grid" && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  REQUIRE(app.worker.stage() == "evaluating the grid");
  const float at_cancel = app.worker.fraction();
  CHECK(at_cancel < 0.5f);  // pressed while the job runs, not after it
  const auto pressed = std::chrono::steady_clock::now();
  app.worker.cancel();
  app.worker.wait();
  const double stopped_after =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed).count();
  INFO("Cancel at " << at_cancel << " of the grid, stopped " << stopped_after << " s later");
  CHECK_FALSE(app.worker.busy());
  CHECK(app.worker.abandoned() == 0);  // it stopped at its next check, within the grace period
  CHECK(stopped_after < 1.0);

  CHECK(app.document.find_by_name(core::EntityKind::Dataset, "big") == core::kNoEntity);
  CHECK(app.document.ids(core::EntityKind::Dataset).size() == datasets);
  CHECK(app.document.ids(core::EntityKind::VisualLayer).size() == layers);
  CHECK(app.undo_stack.count() == steps);
  CHECK(app.undo_stack.index() == done);
  CHECK(app.undo_stack.undo_text() == top);
  CHECK(app.interpolate.last_result != "big");
  CHECK(log_lines_with(app, "Interpolating f with adit.interpolator.inverse_distance: cancelled") ==
        1);
  CHECK(log_lines_with(app, "dataset 'big'") == 0);

  // The next run starts (the worker is free) and adds its grid as one step.
  run_script_line(app, "interpolate " + csv.string() +
                           " --field f --plugin adit.interpolator.inverse_distance --grid " +
                           small_grid + " --as after");
  app.worker.wait();
  CHECK(app.interpolate.last_result == "after");
  const core::EntityId after = app.document.find_by_name(core::EntityKind::Dataset, "after");
  REQUIRE(after != core::kNoEntity);
  const auto& data = std::get<core::DatasetData>(app.document.at(after).data);
  REQUIRE(data.grids.size() == 1);
  CHECK(data.grids[0].dims == std::array<int, 3>{9, 9, 9});
  CHECK(app.document.ids(core::EntityKind::Dataset).size() == datasets + 1);
  CHECK(app.undo_stack.count() == steps + 1);
  CHECK(log_lines_with(app, "dataset 'after'") == 1);
  CHECK(app.document.find_by_name(core::EntityKind::Dataset, "first") != core::kNoEntity);
}
