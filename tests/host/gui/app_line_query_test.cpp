// Analysis > Line query and File > Export results in the App (no window),
// driven by their script lines. Truth: Kirsch's sphere, a spherical opening
// of radius a under hydrostatic p, has sigma_rr = p (1 - a^3/r^3) and
// sigma_tt = p (1 + a^3 / (2 r^3)); along the x axis those are sxx and
// syy = szz (the same test as `adit probe --line`: the bundled 642-node
// sphere is within 2% of p from r = 1.25a, points with r < 0.85a inside).
// The exported files read back with the host's VTK readers hold the
// document's results.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/script.h"

#include "core/document/commands.h"
#include "core/io/vtk_reader.h"
#include "render/image.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream in(row);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!row.empty() && row.back() == ',') cells.emplace_back();
  return cells;
}

// The sphere example under hydrostatic p, analysed with its plan grid only.
void analyse_hydrostatic_sphere(App& app, double p) {
  REQUIRE(app.registry.find("adit.solver.bem"));
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/sphere.adit");
  app.worker.wait();
  const core::EntityId box = app.document.find_by_name(core::EntityKind::Grid, "box");
  if (box != core::kNoEntity) app.document.remove(box);
  core::FieldStressSpec field = app.document.settings().field_stress;
  field.form = core::FieldStressSpec::Form::Components;
  field.components = {p, p, p, 0, 0, 0};
  app.undo_stack.push(std::make_unique<core::SetFieldStressCommand>(field));
  app.undo_stack.clear();
  app.run_analysis();
  app.worker.wait();
  REQUIRE(app.has_solution());
}

const core::DatasetData& results_of(const App& app) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, "results");
  REQUIRE(id != core::kNoEntity);
  return std::get<core::DatasetData>(app.document.at(id).data);
}

}  // namespace

TEST_CASE("line-query samples the sphere along x and writes its CSV and graph",
          "[gui][line_query]") {
  const fs::path dir = test::fresh_app_home("gui_line_query_home");
  App app(test::quiet_options());
  const double p = 20.0;
  analyse_hydrostatic_sphere(app, p);

  const fs::path csv = dir / "line.csv", png = dir / "line.png";
  run_script_line(app, "line-query 0,0,0 4,0,0 41 s1 " + csv.string() + " " + png.string());
  app.worker.wait();
  REQUIRE(app.line_query.result);
  const core::PointQuery& query = *app.line_query.result;
  REQUIRE(query.points.size() == 41);

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header.rfind("distance,x,y,z,sxx,syy,szz,sxy,syz,szx,s1,s2,s3,ux,uy,uz,inside", 0) == 0);
  int rows = 0, inside = 0, compared = 0;
  for (std::string row; std::getline(in, row); ++rows) {
    const std::vector<std::string> cells = cells_of(row);
    REQUIRE(cells.size() >= 17);
    const double d = std::stod(cells[0]), x = std::stod(cells[1]);
    CHECK(d == Approx(x).margin(1e-12));
    CHECK(x == Approx(0.1 * rows).margin(1e-12));
    if (cells[16] == "1") {  // inside: no values
      CHECK(x < 1.25);
      CHECK(cells[4].empty());
      CHECK(std::isnan(core::query_value(query, std::size_t(rows), "s1")));
      inside += x < 0.85;
      continue;
    }
    CHECK(x >= 0.85);
    CHECK(cells[16] == "0");
    // The CSV holds the values the graph draws.
    CHECK(std::stod(cells[10]) ==
          Approx(core::query_value(query, std::size_t(rows), "s1")).epsilon(1e-12));
    if (x < 1.25) continue;
    const double a3 = 1.0 / (x * x * x);
    CHECK(std::stod(cells[4]) == Approx(p * (1 - a3)).margin(0.02 * p));       // sxx = sigma_rr
    CHECK(std::stod(cells[5]) == Approx(p * (1 + a3 / 2)).margin(0.02 * p));   // syy = sigma_tt
    CHECK(std::stod(cells[6]) == Approx(p * (1 + a3 / 2)).margin(0.02 * p));   // szz = sigma_tt
    CHECK(std::stod(cells[10]) == Approx(p * (1 + a3 / 2)).margin(0.02 * p));  // s1
    CHECK(std::stod(cells[12]) == Approx(p * (1 - a3)).margin(0.02 * p));      // s3
    ++compared;
  }
  CHECK(rows == 41);
  CHECK(inside == 9);     // x = 0 ... 0.8
  CHECK(compared == 28);  // x = 1.3 ... 4.0

  // The graph: a white picture with black axes and text, and the blue polyline.
  const render::Image image = render::read_png(png.string());
  CHECK(image.width == 800);
  CHECK(image.height == 500);
  std::size_t blue = 0, dark = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* px = image.pixel(x, y);
      blue += px[2] > 150 && px[0] < 80;
      dark += px[0] < 60 && px[1] < 60 && px[2] < 60;
    }
  CHECK(blue > 300);   // the curve from distance 0.9 to 4
  CHECK(dark > 1000);  // two axes of 2 pixels and the labels

  // Ticks are round numbers covering the range.
  const std::vector<double> ticks = round_ticks(0, 4);
  CHECK(ticks == std::vector<double>{0, 1, 2, 3, 4});
  CHECK(round_ticks(19.2, 30.1) == std::vector<double>{20, 25, 30});
  const std::vector<double> small = round_ticks(-0.13, 0.07);  // 0.2 / 5 rounds up to steps of 0.05
  REQUIRE(small.size() == 4);
  for (std::size_t k = 0; k < small.size(); ++k)
    CHECK(small[k] == Approx(-0.1 + 0.05 * double(k)).margin(1e-15));
  CHECK(small[2] == 0.0);
  CHECK(tick_label(-0.05, 0.05) == "-0.05");
  CHECK(tick_label(0.5, 0.5) == "0.5");

  // Bad lines are refused with their usage or reason.
  CHECK_THROWS_WITH(run_script_line(app, "line-query 0,0 4,0,0 41 s1 x.csv"),
                    Catch::Contains("X,Y,Z"));
  CHECK_THROWS_WITH(run_script_line(app, "line-query 0,0,0 4,0,0 1 s1 x.csv"),
                    Catch::Contains("SAMPLES"));
  CHECK_THROWS(run_script_line(app, "line-query 1,1,1 1,1,1 11 s1 x.csv"));
  CHECK_THROWS_AS(core::query_value(query, 40, "sigma9"), Error);
  CHECK_THROWS_AS(core::query_value(query, 0, "sigma9"), Error);  // inside, still a bad name
}

TEST_CASE("export-results writes walls.vtu and the grids' .vti with the document's results",
          "[gui][line_query]") {
  const fs::path dir = test::fresh_app_home("gui_export_results_home");
  App app(test::quiet_options());
  CHECK_THROWS_WITH(app.export_results((dir / "none").string()), Catch::Contains("no results"));
  analyse_hydrostatic_sphere(app, 20.0);
  const fs::path out = dir / "export";
  run_script_line(app, "export-results " + out.string());
  CHECK_FALSE(fs::exists(out / "picked.csv"));  // nothing picked
  const core::DatasetData& results = results_of(app);

  const std::vector<TriangleSurface> walls = core::read_vtu((out / "walls.vtu").string());
  REQUIRE(walls.size() == results.surfaces.size());
  for (std::size_t s = 0; s < walls.size(); ++s) {
    REQUIRE(walls[s].vertices.size() == results.surfaces[s].vertices.size());
    const Field* read = walls[s].point_fields.find("sigma1");
    const Field* held = results.surfaces[s].point_fields.find("sigma1");
    REQUIRE(read);
    REQUIRE(held);
    REQUIRE(read->values.size() == held->values.size());
    for (std::size_t i = 0; i < read->values.size(); ++i)
      CHECK(read->values[i] == Approx(held->values[i]).epsilon(1e-12));
  }
  REQUIRE(results.grids.size() == 1);
  const Grid3D plan = core::read_vti((out / (results.grids[0].name + ".vti")).string());
  CHECK(plan.point_count() == results.grids[0].point_count());
  const Field* read = plan.fields.find("sigma3");
  const Field* held = results.grids[0].fields.find("sigma3");
  REQUIRE(read);
  REQUIRE(held);
  REQUIRE(read->values.size() == held->values.size());
  std::size_t compared = 0;
  for (std::size_t i = 0; i < read->values.size(); ++i) {
    if (results.grids[0].mask[i]) {
      CHECK(plan.mask.at(i) != 0);  // inside the opening, as the file says
      continue;
    }
    CHECK(read->values[i] == Approx(held->values[i]).epsilon(1e-12));
    ++compared;
  }
  CHECK(compared > 0);
}
