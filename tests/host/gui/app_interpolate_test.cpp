// Analysis > Interpolate in the App (no window), driven by its script line.
// Truth: a linear field f = 2x - y + 3z + 5 sampled at the corners of a box
// and at points inside it. Delaunay-linear reproduces a linear field inside
// the hull (every grid node to rounding), inverse-distance (Shepard) does
// not (only at its data points); the values at each node equal what the
// built `adit interpolate` writes for the same CSV and grid. A dataset's
// own points (the seismic example's event magnitudes) give what the CLI
// gives for the same points written to a CSV.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/script.h"
#include "run_adit.h"

#include "core/io/vtk_reader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

double linear(const Vec3& p) {
  return 2 * p.x - p.y + 3 * p.z + 5;
}

// The 8 corners of the box 40 x 30 x 20 from the origin and 52 points inside.
fs::path write_linear_samples(const fs::path& dir) {
  const fs::path path = dir / "linear.csv";
  std::ofstream out(path);
  out << "name,x,y,z,f\n";
  std::vector<Vec3> points;
  for (double x : {0.0, 40.0})
    for (double y : {0.0, 30.0})
      for (double z : {0.0, 20.0}) points.push_back({x, y, z});
  unsigned state = 11;
  auto next = [&state] {
    state = state * 1103515245u + 12345u;
    return double((state >> 8) % 10000u) / 10000.0;
  };
  while (points.size() < 60) points.push_back({1 + 38 * next(), 1 + 28 * next(), 1 + 18 * next()});
  int n = 0;
  for (const Vec3& p : points) {
    char row[160];
    std::snprintf(row, sizeof row, "s%d,%.17g,%.17g,%.17g,%.17g\n", n++, p.x, p.y, p.z, linear(p));
    out << row;
  }
  return path;
}

const Grid3D& only_grid(const App& app, const std::string& dataset) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, dataset);
  REQUIRE(id != core::kNoEntity);
  const auto& data = std::get<core::DatasetData>(app.document.at(id).data);
  REQUIRE(data.grids.size() == 1);
  return data.grids[0];
}

const std::vector<double>& field_values(const Grid3D& grid, const std::string& field) {
  for (const Field& f : grid.fields.fields)
    if (f.name == field) return f.values;
  FAIL("no field " << field << " on grid " << grid.name);
  static const std::vector<double> none;
  return none;
}

// The same input through the built `adit interpolate`: its .vti read back.
Grid3D cli_grid(const fs::path& csv, const std::string& field, const std::string& plugin,
                const std::string& grid, const fs::path& out, const std::string& params = "") {
  const adit::test::Run run = adit::test::run_adit(
      "interpolate '" + csv.string() + "' --field '" + field + "' --plugin " + plugin + " " +
          params + " --grid " + grid + " -o '" + out.string() + "'",
      ADIT_BUILD_PLUGIN_DIR);
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  return core::read_vti(out.string());
}

std::size_t layers_showing(const App& app, const std::string& grid) {
  std::size_t n = 0;
  for (core::EntityId id : app.document.ids(core::EntityKind::VisualLayer)) {
    const auto& layer = std::get<core::VisualLayerData>(app.document.at(id).data);
    n += layer.plugin == "adit.visualizer.cutting_plane" && layer.parameters.has("grid") &&
         layer.parameters.text("grid") == grid;
  }
  return n;
}

}  // namespace

TEST_CASE(
    "interpolate: Delaunay-linear is exact on a linear field, Shepard is not, both as adit "
    "interpolate writes",
    "[gui][interpolate]") {
  const fs::path dir = gui::test::fresh_app_home("gui_interpolate_home");
  App app(gui::test::quiet_options());
  REQUIRE(app.registry.find("adit.interpolator.delaunay_linear"));
  const fs::path csv = write_linear_samples(dir);
  const std::string box = "0,0,0,40,30,20,8,6,4";

  run_script_line(app, "interpolate " + csv.string() +
                           " --field f --plugin adit.interpolator.delaunay_linear --grid " + box);
  app.worker.wait();
  const std::string delaunay_name = "linear f (delaunay_linear)";
  CHECK(app.interpolate.last_result == delaunay_name);
  const Grid3D delaunay = only_grid(app, delaunay_name);
  CHECK(delaunay.name == delaunay_name);
  REQUIRE(delaunay.dims == std::array<int, 3>{9, 7, 5});
  const std::vector<double>& exact = field_values(delaunay, "f");
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i)
        CHECK(exact[delaunay.index(i, j, k)] ==
              Approx(linear(delaunay.point(i, j, k))).margin(1e-9));
  CHECK(layers_showing(app, delaunay_name) == 1);

  // Shepard (power 3) reproduces its data (the box's corners are nodes)
  // but not the field between them.
  run_script_line(
      app, "interpolate " + csv.string() +
               " --field f --plugin adit.interpolator.inverse_distance --param power=3 --grid " +
               box);
  app.worker.wait();
  const std::string shepard_name = "linear f (inverse_distance)";
  const Grid3D shepard = only_grid(app, shepard_name);
  const std::vector<double>& idw = field_values(shepard, "f");
  double worst = 0;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i)
        worst = std::max(worst,
                         std::fabs(idw[shepard.index(i, j, k)] - exact[delaunay.index(i, j, k)]));
  CHECK(worst > 5.0);  // the field spans 5 .. 145
  CHECK(idw[shepard.index(0, 0, 0)] == Approx(linear({0, 0, 0})).margin(1e-9));
  CHECK(idw[shepard.index(8, 6, 4)] == Approx(linear({40, 30, 20})).margin(1e-9));
  CHECK(app.document.ids(core::EntityKind::Dataset).size() ==
        2);  // another plugin adds beside the first

  // The same nodes as the command line writes for the same CSV and grid.
  const Grid3D cli_delaunay =
      cli_grid(csv, "f", "adit.interpolator.delaunay_linear", box, dir / "delaunay.vti");
  const Grid3D cli_shepard = cli_grid(csv, "f", "adit.interpolator.inverse_distance", box,
                                      dir / "shepard.vti", "--param power=3");
  REQUIRE(cli_delaunay.dims == delaunay.dims);
  REQUIRE(cli_shepard.dims == shepard.dims);
  const std::vector<double>& cli_exact = field_values(cli_delaunay, "f");
  const std::vector<double>& cli_idw = field_values(cli_shepard, "f");
  for (std::size_t n = 0; n < exact.size(); ++n) {
    CHECK(cli_exact[n] == Approx(exact[n]).epsilon(1e-14));
    CHECK(cli_idw[n] == Approx(idw[n]).epsilon(1e-14));
  }

  // Each run is one undo step (its dataset and its cutting plane).
  const std::size_t layers = app.document.ids(core::EntityKind::VisualLayer).size();
  app.undo();
  CHECK(app.document.find_by_name(core::EntityKind::Dataset, shepard_name) == core::kNoEntity);
  CHECK(app.document.ids(core::EntityKind::VisualLayer).size() == layers - 1);
  app.redo();
  CHECK(only_grid(app, shepard_name).dims == shepard.dims);

  // The same plugin again replaces its own dataset (and keeps its one plane).
  run_script_line(
      app, "interpolate " + csv.string() +
               " --field f --plugin adit.interpolator.delaunay_linear --grid 0,0,0,40,30,20,4,3,2");
  app.worker.wait();
  CHECK(only_grid(app, delaunay_name).dims == std::array<int, 3>{5, 4, 3});
  CHECK(app.document.ids(core::EntityKind::Dataset).size() == 2);
  CHECK(layers_showing(app, delaunay_name) == 1);
}

TEST_CASE(
    "interpolate a dataset's own points: the seismic example's magnitudes as adit interpolate "
    "gives them",
    "[gui][interpolate]") {
  const fs::path dir = gui::test::fresh_app_home("gui_interpolate_dataset_home");
  App app(gui::test::quiet_options());
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse_seismic.adit");
  app.worker.wait();
  const std::vector<std::string> datasets = interpolable_datasets(app.document);
  CHECK(std::find(datasets.begin(), datasets.end(), "events") != datasets.end());
  const std::vector<std::string> fields = interpolable_fields(app.document, "events");
  CHECK(std::find(fields.begin(), fields.end(), "magnitude") != fields.end());

  // The document tree's Interpolate... on the catalogue fills the form.
  app.interpolate.from_csv = true;
  app.interpolate.field = "magnitude";
  open_interpolate_form(app.interpolate, app.document, "events");
  CHECK(app.interpolate.open);
  CHECK_FALSE(app.interpolate.from_csv);
  CHECK(app.interpolate.dataset == "events");
  CHECK(app.interpolate.field == "magnitude");  // one of its scalars: kept
  open_interpolate_form(app.interpolate, app.document, "velocity");
  CHECK(app.interpolate.field == interpolable_fields(app.document, "velocity").front());

  // No --grid: the events' box with 32 cells along its longest side.
  run_script_line(
      app,
      "interpolate events --field magnitude --plugin adit.interpolator.inverse_distance --as "
      "\"magnitude map\"");
  app.worker.wait();
  const Grid3D grid = only_grid(app, "magnitude map");
  const core::GridSpec& spec = app.interpolate.grid;
  CHECK(std::max({spec.cells[0], spec.cells[1], spec.cells[2]}) == 32);

  // The events with a magnitude, written out, through the command line.
  const core::ScatteredSamples samples = form_samples(app.document, app.interpolate);
  const fs::path csv = dir / "magnitudes.csv";
  {
    std::ofstream out(csv);
    out << "x,y,z,magnitude\n";
    for (std::size_t n = 0; n < samples.points.size(); ++n) {
      char row[160];
      std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g\n", samples.points[n].x,
                    samples.points[n].y, samples.points[n].z, samples.values[n]);
      out << row;
    }
  }
  char box[400];
  std::snprintf(box, sizeof box, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d", spec.origin.x,
                spec.origin.y, spec.origin.z, spec.size.x, spec.size.y, spec.size.z, spec.cells[0],
                spec.cells[1], spec.cells[2]);
  const Grid3D cli =
      cli_grid(csv, "magnitude", "adit.interpolator.inverse_distance", box, dir / "magnitude.vti");
  REQUIRE(cli.dims == grid.dims);
  const std::vector<double>& ours = field_values(grid, "magnitude");
  const std::vector<double>& theirs = field_values(cli, "magnitude");
  for (std::size_t n = 0; n < ours.size(); ++n) CHECK(theirs[n] == Approx(ours[n]).epsilon(1e-12));
}

TEST_CASE("interpolate refuses what it cannot run, naming why", "[gui][interpolate]") {
  const fs::path dir = gui::test::fresh_app_home("gui_interpolate_refusals_home");
  App app(gui::test::quiet_options());
  const fs::path csv = write_linear_samples(dir);
  CHECK_THROWS_WITH(run_script_line(app, "interpolate"), Catch::StartsWith("usage: interpolate"));
  CHECK_THROWS_WITH(run_script_line(app, "interpolate nowhere --field f"),
                    Catch::Contains("no dataset 'nowhere' and there is no file of that name"));
  CHECK_THROWS_WITH(run_script_line(app, "interpolate " + csv.string()),
                    Catch::Contains("--field NAME is required"));
  CHECK_THROWS_WITH(run_script_line(app, "interpolate " + csv.string() + " --field g"),
                    Catch::Contains("no column 'g'"));
  CHECK_THROWS_WITH(run_script_line(app, "interpolate " + csv.string() +
                                             " --field f --plugin adit.visualizer.cutting_plane"),
                    Catch::Contains("no interpolator plugin 'adit.visualizer.cutting_plane'"));
  CHECK_THROWS_WITH(
      run_script_line(app,
                      "interpolate " + csv.string() +
                          " --field f --plugin adit.interpolator.delaunay_linear --param power=2"),
      Catch::Contains("power"));
  CHECK_THROWS_WITH(
      run_script_line(app, "interpolate " + csv.string() + " --field f --grid 0,0,0,1,1,1,1,1"),
      Catch::Contains("interpolate --grid needs ORIGIN,SIZE,CELLS"));
  CHECK(app.document.ids(core::EntityKind::Dataset).empty());
}
