// Analysis > Run in the App (no window): results become the "results"
// dataset with a wall contours layer as the first display; a far-field edit
// updates them by superposition. Truth: linear elasticity, so doubling the far field
// doubles every stress, and undoing the edit brings the first values back.
#include "gui/app.h"
#include "app_test_home.h"

#include "core/document/commands.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

const core::DatasetData* results_of(const App& app) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, "results");
  return id == core::kNoEntity ? nullptr : &std::get<core::DatasetData>(app.document.at(id).data);
}

std::vector<double> wall_sigma1(const App& app) {
  const core::DatasetData* results = results_of(app);
  REQUIRE(results);
  REQUIRE_FALSE(results->surfaces.empty());
  const Field* field = results->surfaces.front().point_fields.find("sigma1");
  REQUIRE(field);
  return field->values;
}

}  // namespace

TEST_CASE("Analysis > Run makes results and a far-field edit superposes without a new solve", "[gui][analysis]") {
  test::fresh_app_home("gui_analysis_home");
  App app(test::quiet_options());
  // All built with the tests (add_dependencies): a missing one fails here.
  REQUIRE(app.registry.find("adit.solver.bem"));
  REQUIRE(app.registry.find("adit.visualizer.wall_contours"));
  REQUIRE(app.registry.find("adit.visualizer.cutting_plane"));
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  // Only the small plan grid, to keep the test quick.
  const core::EntityId box = app.document.find_by_name(core::EntityKind::Grid, "box");
  if (box != core::kNoEntity) app.document.remove(box);
  app.undo_stack.clear();

  app.run_analysis();
  CHECK(app.worker.busy());
  app.worker.wait();
  REQUIRE(app.has_solution());
  const core::DatasetData* results = results_of(app);
  REQUIRE(results);
  CHECK(results->source_file.empty());  // derived: not saved with the model
  REQUIRE(results->grids.size() == 1);
  const Grid3D& plan = results->grids[0];
  CHECK(plan.mask.size() == plan.point_count());
  CHECK(plan.fields.find("sigma1"));
  // The plan grid passes through the sphere (radius 1): some points masked.
  std::size_t masked = 0;
  for (std::uint8_t m : plan.mask) masked += m;
  CHECK(masked > 0);
  CHECK(masked < plan.point_count());
  // The first display, as one undo step.
  const std::vector<core::EntityId> layers = app.document.ids(core::EntityKind::VisualLayer);
  REQUIRE(layers.size() == 1);
  CHECK(std::get<core::VisualLayerData>(app.document.at(layers[0]).data).plugin == "adit.visualizer.wall_contours");
  CHECK(app.undo_stack.can_undo());
  const std::vector<double> before = wall_sigma1(app);
  const int undo_steps_before = app.undo_stack.count();

  // Double the far field: every stress doubles (linear elasticity); the
  // solution object never enters the undo stack, only the settings do.
  core::FieldStressSpec doubled = app.document.settings().field_stress;
  for (auto& p : doubled.principal) p.magnitude *= 2.0;
  for (double& c : doubled.components) c *= 2.0;
  app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(doubled));
  CHECK(app.undo_stack.count() == undo_steps_before + 1);
  app.tick();  // starts the update on the worker
  app.worker.wait();
  const std::vector<double> after = wall_sigma1(app);
  REQUIRE(after.size() == before.size());
  // Superposition of stored unit responses is exact up to rounding.
  for (std::size_t i = 0; i < before.size(); ++i) CHECK(after[i] == Approx(2.0 * before[i]).epsilon(1e-9).margin(1e-9));

  app.undo();
  app.tick();
  app.worker.wait();
  const std::vector<double> restored = wall_sigma1(app);
  for (std::size_t i = 0; i < before.size(); ++i) CHECK(restored[i] == Approx(before[i]).epsilon(1e-9).margin(1e-9));

  // A cutting plane swept by the offset slider: each drag frame pushes a
  // SetParameterCommand; they merge into one undo step until the drag ends.
  {
    app.add_visual_layer("adit.visualizer.cutting_plane");
    const core::EntityId plane = app.selected;
    REQUIRE(app.document.contains(plane));
    const auto range = render::plane_sweep_range(
        app.document, std::get<core::VisualLayerData>(app.document.at(plane).data).parameters);
    REQUIRE(range);  // the plan grid, at z = 0
    CHECK(range->first == Approx(0.0).margin(1e-12));
    const int steps = app.undo_stack.count();
    for (const char* offset : {"0.1", "0.2", "0.3"})
      app.undo_stack.push(std::make_unique<core::SetParameterCommand>(plane, "positions", std::string(offset)));
    app.undo_stack.break_merge();
    CHECK(app.undo_stack.count() == steps + 1);
    CHECK(std::get<core::VisualLayerData>(app.document.at(plane).data).parameters.text("positions") == "0.3");
    app.undo();
    CHECK(std::get<core::VisualLayerData>(app.document.at(plane).data).parameters.text("positions").empty());
  }

  app.clear_results();
  CHECK_FALSE(app.has_solution());
  CHECK_FALSE(results_of(app));
}

TEST_CASE("Analysis > Run refuses a defective mesh and solves it only when confirmed", "[gui][analysis]") {
  test::fresh_app_home("gui_analysis_defects_home");
  App app(test::quiet_options());
  REQUIRE(app.registry.find("adit.solver.bem"));
  // A stope with a hole and a drift wound inward through its wall.
  app.open(std::string(ADIT_SOURCE_DIR) + "/tests/host/gui/mesh_defects.adit");
  app.worker.wait();
  app.run_analysis();
  app.worker.wait();
  CHECK_FALSE(app.has_solution());
  CHECK(results_of(app) == nullptr);
  CHECK(app.dialog == Dialog::ConfirmDefectiveSolve);
  REQUIRE(app.refused_mesh_defects.size() == 3);
  CHECK(app.refused_mesh_defects[0].find("'stope' hole of 3 edges") != std::string::npos);
  CHECK(app.refused_mesh_defects[1].find("inside-out surface") != std::string::npos);
  CHECK(app.refused_mesh_defects[2].find("intersecting triangle pairs") != std::string::npos);

  // "Solve anyway" in that popup.
  app.dialog = Dialog::None;
  app.run_analysis(true);
  app.worker.wait();
  CHECK(app.has_solution());
  bool warned = false;
  for (const LogLine& line : app.log.lines())
    warned |= line.level == LogLevel::Warning && line.text.find("solving a defective mesh as asked") != std::string::npos;
  CHECK(warned);
}
