// The Seismic controls in the App (no window): a script's `events` lines set
// the time window and magnitude range of the example catalogue, and the
// density dataset that follows them holds exactly the events in the window
// (counted here straight from the CSV); playback moves the window; a pick
// names the event's columns; the background density job runs only the
// newest of the requests made while it was busy.
#include "app_test_home.h"
#include "gui/app.h"
#include "gui/density_job.h"
#include "gui/script.h"

#include "core/seismic/event_time.h"

#include <catch2/catch.hpp>

#include <ctime>
#include <fstream>
#include <sstream>

using namespace adit;
using namespace adit::gui;

namespace {

struct CsvEvent {
  double time, magnitude;
  Vec3 position;  // x east, y north, z up (the CSV's depth is down)
};

// assets/examples/powerhouse_events.csv read independently of the importer.
std::vector<CsvEvent> read_example_csv() {
  std::ifstream in(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse_events.csv");
  std::string line;
  std::getline(
      in,
      line);  // EventID,Year,Month,Day,Hour,Minute,Second,Easting,Northing,Depth,Magnitude,Energy
  std::vector<CsvEvent> events;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    std::tm tm{};
    tm.tm_year = int(v[1]) - 1900;
    tm.tm_mon = int(v[2]) - 1;
    tm.tm_mday = int(v[3]);
    tm.tm_hour = int(v[4]);
    tm.tm_min = int(v[5]);
    events.push_back({double(timegm(&tm)) + v[6], v[10], {v[7], v[8], -v[9]}});
  }
  return events;
}

// Events in [from, to] inside the model's "volume" grid box.
std::size_t count_in_volume(const std::vector<CsvEvent>& events, double from, double to) {
  const Vec3 lo{-15, -25, -15}, hi{75, 59, 45};
  std::size_t n = 0;
  for (const CsvEvent& e : events)
    n += e.time >= from && e.time <= to && e.position.x >= lo.x && e.position.x <= hi.x &&
                 e.position.y >= lo.y && e.position.y <= hi.y && e.position.z >= lo.z &&
                 e.position.z <= hi.z
             ? 1
             : 0;
  return n;
}

double density_total(const App& app, const std::string& name) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Dataset, name);
  REQUIRE(id != core::kNoEntity);
  const auto& data = std::get<core::DatasetData>(app.document.at(id).data);
  REQUIRE(data.grids.size() == 1);
  const Grid3D& grid = data.grids[0];
  const Field* field = grid.fields.find("event_density");
  REQUIRE(field);
  double sum = 0;
  for (double v : field->values) sum += v;
  return sum * grid.spacing.x * grid.spacing.y * grid.spacing.z;
}

bool logged(const App& app, const std::string& text) {
  for (const LogLine& line : app.log.lines())
    if (line.text.find(text) != std::string::npos) return true;
  return false;
}

void open_example(App& app) {
  app.open(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse_seismic.adit");
  app.worker.wait();
  app.tick();
  REQUIRE(SeismicState::catalogues(app).size() == 1);
}

}  // namespace

TEST_CASE("a script's time window changes the event density layer, whose total is the events in it",
          "[gui][seismic]") {
  test::fresh_app_home("gui_seismic_density_home");
  App app(test::quiet_options());
  open_example(app);
  const std::vector<CsvEvent> csv = read_example_csv();
  REQUIRE(csv.size() == 3000);

  const double from = *core::seismic::parse_time("2026-03-10"),
               to = *core::seismic::parse_time("2026-03-24T12:00");
  run_script_line(app, "events time 2026-03-10 2026-03-24T12:00");
  run_script_line(app, "events density count grid volume");
  const std::size_t first = count_in_volume(csv, from, to);
  CHECK(first > 100);
  CHECK(density_total(app, "events event density") == Approx(double(first)).epsilon(1e-9));

  // A later window: the same layer follows.
  const double later = *core::seismic::parse_time("2026-04-01");
  run_script_line(app, "events time 2026-03-24T12:00 2026-04-01");
  const std::size_t second = count_in_volume(csv, to, later);
  CHECK(second != first);
  CHECK(density_total(app, "events event density") == Approx(double(second)).epsilon(1e-9));

  // A cutting plane through it draws the density (a grid visualizer reads any dataset's grid).
  run_script_line(app,
                  "layer "
                  "adit.visualizer.cutting_plane:orientation=plan,positions=10,field=event_density,"
                  "grid=event_density");
  std::vector<std::string> errors;
  const render::Scene scene =
      render::scene_with_layers(app.document, app.layers, app.viewport.options(), errors);
  // (The example's own layers of stresses fail here: it is not analysed.)
  for (const std::string& e : errors) CHECK(e.find("event_density") == std::string::npos);
  bool density_bar = false;
  for (const render::ColourBar& bar : scene.colour_bars)
    density_bar |= bar.title == "event_density";
  CHECK(density_bar);

  // Distribute spreads the same events over the vertices: same total.
  run_script_line(app, "events density distribute grid volume");
  CHECK(density_total(app, "events event density") == Approx(double(second)).epsilon(1e-9));

  // The magnitude range counts in the log, as the panel shows them.
  run_script_line(app, "events time off");
  run_script_line(app, "events magnitude -1 0.5");
  std::size_t in_range = 0;
  for (const CsvEvent& e : csv) in_range += e.magnitude >= -1 && e.magnitude <= 0.5 ? 1 : 0;
  CHECK(logged(app, "events: " + std::to_string(in_range) + " of 3000 events shown"));

  run_script_line(app, "events density off");
  CHECK(app.document.find_by_name(core::EntityKind::Dataset, "events event density") ==
        core::kNoEntity);
  CHECK_THROWS_WITH(run_script_line(app, "events density count grid section"),
                    Catch::Contains("flat"));
  CHECK_THROWS_WITH(run_script_line(app, "events colour depth"), Catch::Contains("'depth'"));
  CHECK_THROWS_WITH(run_script_line(app, "events time 2026-03-10 2026-03-01"),
                    Catch::Contains("before"));
}

TEST_CASE("playing moves the time window forward and picking names an event's columns",
          "[gui][seismic]") {
  test::fresh_app_home("gui_seismic_play_home");
  App app(test::quiet_options());
  open_example(app);
  const double from = *core::seismic::parse_time("2026-03-10");
  run_script_line(app, "events time 2026-03-10 2026-03-12");
  run_script_line(app, "events play 2 once");
  run_script_line(app, "events advance 1.5");  // 1.5 s at 2 days a second: 3 days on
  const render::EventDisplay& d = SeismicState::display(app, "events");
  CHECK(*d.filter.from == Approx(from + 3 * 86400.0));
  CHECK(*d.filter.to - *d.filter.from == Approx(2 * 86400.0));
  // Without loop it stops at the end of the catalogue.
  run_script_line(app, "events advance 100");
  CHECK_FALSE(app.seismic.controls("events").playback.playing);
  CHECK(*d.filter.from == Approx(*core::seismic::parse_time("2026-04-15T03:00:22.727")));

  run_script_line(app, "events time off");
  const std::vector<CsvEvent> csv = read_example_csv();
  // The first event of the CSV: EventID 1, at 2026-03-02T06:15:53.567.
  const Vec3 p = csv[0].position;
  std::ostringstream line;
  line.precision(17);
  line << "events pick " << p.x << " " << p.y << " " << p.z;
  run_script_line(app, line.str());
  bool found = false;
  for (const LogLine& l : app.log.lines())
    if (l.text.find("picked event") != std::string::npos) {
      found = true;
      CHECK(l.text.find("time 2026-03-02T06:15:53.567 UTC;") != std::string::npos);
      CHECK(l.text.find("magnitude -0.85;") != std::string::npos);
      CHECK(l.text.find("energy 2697 J;") != std::string::npos);
      CHECK(l.text.find("x -0.923 m;") != std::string::npos);
      CHECK(l.text.find("z 19.182 m;") != std::string::npos);  // depth -19.182 m, positive down
    }
  CHECK(found);
  // Hidden by a window that ends before it: nothing there.
  run_script_line(app, "events time 2026-03-03 2026-03-04");
  CHECK_THROWS_WITH(run_script_line(app, line.str()), Catch::Contains("no event"));
}

TEST_CASE("the density job runs the newest request once it is free", "[gui][seismic]") {
  auto events = std::make_shared<PointSet>();
  Field time{"time", FieldKind::Scalar, "s", {}};
  for (int i = 0; i < 20000; ++i) {
    events->positions.push_back({double(i % 100), double(i / 100 % 100), double(i / 10000)});
    time.values.push_back(double(i));
  }
  events->attributes.set(time);
  DensityJob job;
  DensityRequest request;
  request.events = events;
  request.box.origin = {0, 0, 0};
  request.box.size = {100, 100, 2};
  request.box.cells = {50, 50, 2};
  for (int to = 1000; to <= 10000; to += 1000) {  // ten moves of a slider
    request.options.filter.to = double(to) - 1;
    job.request(request);
  }
  CHECK(job.busy());
  job.wait();
  std::optional<DensityOutcome> outcome = job.poll();
  REQUIRE(outcome);
  CHECK(outcome->error.empty());
  CHECK(outcome->result.inside == 10000);  // the last request: events 0 .. 9999
  CHECK_FALSE(job.busy());
  CHECK_FALSE(job.poll());
}
