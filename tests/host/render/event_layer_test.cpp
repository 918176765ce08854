// Event catalogues on screen: the spheres drawn are exactly the events in
// the time window and magnitude range (counted independently here), sized
// by the documented laws, coloured with their own bar, and picking a sphere
// returns that event's attributes; at mine coordinates too.
#include "render/event_layer.h"
#include "render/document_scene.h"
#include "render/mock_engine.h"

#include "core/seismic/event_time.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;

namespace {

const double kDay = 86400.0;
const double kStart = 1772432153.0;  // 2026-03-02T06:15:53Z

// n events on a line along x, 1 m apart from `offset`; event i happens i
// hours after kStart with magnitude -2 + 0.01 i and energy 10^(1.5 M + 4.8).
PointSet catalogue(std::size_t n, Vec3 offset = {}) {
  PointSet events;
  events.name = "events";
  Field id{"EventID", FieldKind::Scalar, "", {}}, time{"time", FieldKind::Scalar, "s", {}},
      magnitude{"magnitude", FieldKind::Scalar, "", {}},
      energy{"energy", FieldKind::Scalar, "J", {}};
  for (std::size_t i = 0; i < n; ++i) {
    events.positions.push_back(offset + Vec3{double(i), 0.0, 0.0});
    id.values.push_back(double(i + 100));
    time.values.push_back(kStart + 3600.0 * double(i));
    const double m = -2.0 + 0.01 * double(i);
    magnitude.values.push_back(m);
    energy.values.push_back(std::pow(10.0, 1.5 * m + 4.8));
  }
  for (Field* f : {&id, &time, &magnitude, &energy}) events.attributes.set(*f);
  return events;
}

void add_catalogue(core::Document& document, const PointSet& events) {
  core::DatasetData data;
  data.source_file = "events.csv";
  data.point_sets.push_back(events);
  document.add("events", std::move(data));
}

}  // namespace

TEST_CASE("events outside the time window and magnitude range are not drawn") {
  const PointSet events = catalogue(300);
  EventDisplay display;
  display.filter.from = kStart + 50 * 3600.0;  // events 50 .. 120 by time
  display.filter.to = kStart + 120 * 3600.0;
  display.filter.min_magnitude = -1.5;  // events 50 .. 250 by magnitude (-2 + 0.01 i)
  display.filter.max_magnitude = 0.5;
  const EventGlyphs glyphs = event_glyphs(events, display, "events");
  std::size_t expected = 0;
  for (std::size_t i = 0; i < 300; ++i) {
    const double t = kStart + 3600.0 * double(i), m = -2.0 + 0.01 * double(i);
    expected +=
        t >= *display.filter.from && t <= *display.filter.to && m >= -1.5 && m <= 0.5 ? 1 : 0;
  }
  CHECK(expected == 71);
  CHECK(glyphs.events.size() == expected);
  CHECK(glyphs.layer.kind == LayerKind::Spheres);
  CHECK(glyphs.layer.spheres.centres.size() == expected);
  CHECK(glyphs.layer.spheres.radii.size() == expected);
  CHECK(glyphs.total == 300);
  CHECK(glyphs.events.front() == 50);
  CHECK(glyphs.events.back() == 120);
  for (std::size_t k = 0; k < glyphs.events.size(); ++k)
    CHECK(glyphs.layer.spheres.centres[k] == events.positions[glyphs.events[k]]);

  SECTION("through the document's scene and a render engine") {
    core::Document document;
    add_catalogue(document, events);
    SceneOptions options;
    options.events.per_dataset["events"] = display;
    const Scene scene = scene_from_document(document, options);
    MockEngine engine;
    SceneRenderer renderer(engine);
    renderer.upload(scene);
    renderer.draw(scene, {});
    std::size_t drawn = 0, bars = 0;
    for (const MockEngine::Call& call : engine.last_frame()) {
      if (call.kind == MockEngine::CallKind::Mesh)
        drawn += engine.meshes().at(call.mesh.value).instances;
      if (call.kind == MockEngine::CallKind::ColourBar) {
        ++bars;
        CHECK(call.bar.title == "magnitude");
      }
    }
    CHECK(drawn == expected);
    CHECK(bars == 1);
    // Another dataset name gets the defaults: every event.
    options.events.per_dataset.clear();
    const Scene all = scene_from_document(document, options);
    REQUIRE(all.layers.size() == 1);
    CHECK(all.layers[0].spheres.centres.size() == 300);
  }
}

TEST_CASE("event sizes follow 10^(M/2) and E^(1/3), clamped to the catalogue's extent") {
  const PointSet events = catalogue(301);  // 300 m long, magnitudes -2 .. 1
  const double diagonal = 300.0;
  const std::vector<double> by_magnitude = event_radii(events, EventSize::Magnitude);
  CHECK(by_magnitude[300] == Approx(diagonal / 40.0));                    // M = 1, the largest
  CHECK(by_magnitude[200] == Approx(diagonal / 40.0 / std::sqrt(10.0)));  // one unit smaller
  CHECK(by_magnitude[100] == Approx(diagonal / 400.0));  // two units: 1/10, the floor
  CHECK(by_magnitude[0] == Approx(diagonal / 400.0));    // clamped
  const std::vector<double> by_energy = event_radii(events, EventSize::Energy);
  // E ~ 10^(1.5 M) makes E^(1/3) ~ 10^(M/2): the two laws agree.
  for (std::size_t i : {300u, 250u, 200u, 150u, 100u, 0u})
    CHECK(by_energy[i] == Approx(by_magnitude[i]));
  for (double r : event_radii(events, EventSize::Uniform)) CHECK(r == Approx(diagonal / 200.0));
}

TEST_CASE("events coloured by time, energy or any column, with a bar naming it") {
  const PointSet events = catalogue(49);
  EventDisplay display;
  display.colour_by = "time";
  EventGlyphs glyphs = event_glyphs(events, display, "events");
  CHECK(glyphs.layer.field == "days since 2026-03-02");
  CHECK(glyphs.layer.unit == "d");
  CHECK(glyphs.layer.spheres.scalars[48] == Approx(2.0));  // 48 hours
  CHECK(glyphs.layer.value_max == Approx(2.0));

  display.colour_by = "energy";
  glyphs = event_glyphs(events, display, "events");
  CHECK(glyphs.layer.field == "log10 energy");
  CHECK(glyphs.layer.unit == "J");
  CHECK(glyphs.layer.spheres.scalars[0] == Approx(1.8));  // 1.5 * -2 + 4.8

  display.colour_by = "EventID";
  display.filter.from = kStart + 40 * 3600.0;
  glyphs = event_glyphs(events, display, "events");
  CHECK(glyphs.layer.spheres.scalars.front() == Approx(140.0));
  // The whole catalogue's range, so colours stay put while the window moves.
  CHECK(glyphs.layer.value_min == Approx(100.0));

  display.colour_by = "depth";
  CHECK_THROWS_WITH(event_glyphs(events, display, "events"),
                    Catch::Contains("'depth'") && Catch::Contains("EventID"));
}

TEST_CASE("picking an event returns its attributes, at mine coordinates too") {
  for (const Vec3 offset : {Vec3{}, Vec3{500000.0, 6000000.0, -1200.0}}) {
    const PointSet events = catalogue(20, offset);
    core::Document document;
    add_catalogue(document, events);
    EventDisplayOptions options;
    // A ray down through event 7 (x = 7 m).
    const Ray ray{offset + Vec3{7.0, 0.0, 100.0}, {0.0, 0.0, -1.0}};
    const std::optional<EventPick> pick = pick_event(document, options, ray);
    REQUIRE(pick);
    CHECK(pick->event == 7);
    CHECK(pick->dataset == "events");
    CHECK(pick->distance == Approx(100.0 - event_radii(events, EventSize::Magnitude)[7]));
    std::map<std::string, std::string> values(pick->attributes.begin(), pick->attributes.end());
    CHECK(values["EventID"] == "107");
    CHECK(values["time"] == core::seismic::format_time(kStart + 7 * 3600.0) + " UTC");
    CHECK(values["time"] == "2026-03-02T13:15:53.000 UTC");
    CHECK(values["magnitude"] == "-1.93");
    CHECK(values.count("energy") == 1);
    char x[64];
    std::snprintf(x, sizeof x, "%.3f m", offset.x + 7.0);
    CHECK(values["x"] == x);

    // Hidden by the window: nothing to pick there.
    options.defaults.filter.to = kStart + 5 * 3600.0;
    CHECK_FALSE(pick_event(document, options, ray));
    // A ray between events misses (radii are below half the spacing here).
    options.defaults.filter.to.reset();
    CHECK_FALSE(pick_event(document, options, {offset + Vec3{7.5, 0.0, 100.0}, {0.0, 0.0, -1.0}}));
  }
}
