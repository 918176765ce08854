// Picking sensors through the viewport's pick function (Viewport::pick_along,
// what a click calls), driven by the script's `pick` line on the seismic
// example. Truth: assets/examples/powerhouse_sensors.csv read here on its
// own (easting, northing, depth down): each column's highest sensor is the
// one a ray from above meets first, with its name and position.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/script.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

using namespace adit;
using namespace adit::gui;

namespace {

struct CsvSensor {
  std::string name;
  Vec3 position;  // x east, y north, z up
};

std::vector<CsvSensor> read_example_sensors() {
  std::ifstream in(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse_sensors.csv");
  std::string line;
  std::getline(in, line);  // name,easting (m),northing (m),depth (m)
  std::vector<CsvSensor> sensors;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string name, e, n, d;
    std::getline(cells, name, ',');
    std::getline(cells, e, ',');
    std::getline(cells, n, ',');
    std::getline(cells, d, ',');
    sensors.push_back({name, {std::stod(e), std::stod(n), -std::stod(d)}});
  }
  return sensors;
}

}  // namespace

TEST_CASE("pick names the sensor a click straight down meets first, with its position",
          "[gui][pick]") {
  gui::test::fresh_app_home("gui_pick_home");
  App app(gui::test::quiet_options());
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse_seismic.adit");
  app.worker.wait();
  const std::vector<CsvSensor> sensors = read_example_sensors();
  REQUIRE(sensors.size() >= 12);

  // Sensors stacked in one column (G01 above G05, ...): the highest is met first.
  std::map<std::pair<double, double>, const CsvSensor*> highest;
  for (const CsvSensor& s : sensors) {
    const CsvSensor*& top = highest[{s.position.x, s.position.y}];
    if (!top || s.position.z > top->position.z) top = &s;
  }
  CHECK(highest.size() < sensors.size());  // the example has stacked sensors
  for (const auto& [column, sensor] : highest) {
    INFO(sensor->name);
    std::ostringstream line;
    line.precision(17);
    line << "pick " << column.first << " " << column.second << " 0";
    run_script_line(app, line.str());
    const auto& pick = app.viewport.picked_sensor();
    REQUIRE(pick);
    CHECK(pick->name == sensor->name);
    CHECK(pick->dataset == "sensors");
    CHECK(pick->position.x == Approx(sensor->position.x).margin(1e-9));
    CHECK(pick->position.y == Approx(sensor->position.y).margin(1e-9));
    CHECK(pick->position.z == Approx(sensor->position.z).margin(1e-9));
    CHECK_FALSE(app.viewport.picked_event());
    CHECK_FALSE(app.viewport.picked());
    CHECK(app.log.lines().back().text.find("picked sensor " + sensor->name + " of sensors at x ") ==
          0);
  }
  // The log line, to the millimetre.
  const CsvSensor& top = *highest[{sensors[0].position.x, sensors[0].position.y}];
  char at[96];
  std::snprintf(at, sizeof at, "x %.3f y %.3f z %.3f", top.position.x, top.position.y,
                top.position.z);
  run_script_line(
      app, "pick " + std::to_string(top.position.x) + " " + std::to_string(top.position.y) + " 0");
  CHECK(app.log.lines().back().text == "picked sensor " + top.name + " of sensors at " + at);

  // Far from every sensor and event: nothing, and the last pick is gone.
  CHECK_THROWS_WITH(run_script_line(app, "pick 5000 5000 0"),
                    Catch::Contains("nothing shown under 5000 5000 0"));
  CHECK_FALSE(app.viewport.picked_sensor());
  CHECK_THROWS_WITH(run_script_line(app, "pick 1 2"), Catch::Contains("usage: pick X Y Z"));
  run_script_line(app, "pick " + std::to_string(sensors[0].position.x) + " " +
                           std::to_string(sensors[0].position.y) + " 0");
  app.viewport.clear_pick();
  CHECK_FALSE(app.viewport.picked_sensor());
}
