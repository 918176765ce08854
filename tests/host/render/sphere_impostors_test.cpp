// Events drawn as impostor spheres (render/sphere_set.h) against picking:
// every pixel of the picture is classified (event, wall, background) and
// compared with what the pick ray through its centre hits first (the
// event's exact sphere, as pick_event casts it, or the wall's triangle),
// at mine coordinates, with a wall cutting through the cloud, at zooms
// where the spheres are plain points (level of detail), sprites and quads.
#include "event_blob.h"
#include "render/document_scene.h"
#include "render/event_layer.h"
#include "render/gl_engine.h"
#include "render/offscreen_context.h"
#include "render/picking.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace adit;
using namespace adit::render;

namespace {

const Vec3 kOffset = test::kMineOffset;

// 60 events in a 40 m blob, magnitudes -2 .. 1.
void add_events(core::Document& document) {
  test::add_event_blob(document, 60, 20.0, 7,
                       [](int i, std::mt19937&) { return -2.0 + 3.0 * (i % 10) / 9.0; });
}

enum class Seen { Background, Event, Wall };

struct Agreement {
  std::size_t event_pixels = 0, mismatches = 0;
  float smallest = 1e30f, largest = 0.0f;  // sphere radii on the screen, pixels
};

Agreement compare(const EventDisplayOptions& events, ViewPreset view, float zoom) {
  core::Document document;
  add_events(document);
  SceneOptions options;
  options.events = events;
  Scene scene = scene_from_document(document, options);
  REQUIRE(scene.layers.size() == 1);
  REQUIRE(scene.layers[0].kind == LayerKind::Spheres);
  DrawStyle& look = scene.layers[0].style;
  look.use_scalars = false;
  look.lit = false;
  look.colour = {1.0f, 0.0f, 0.0f};
  scene.colour_bars.clear();
  // A tilted wall through the middle of the cloud, flat green.
  TriangleSurface wall;
  wall.name = "wall";
  wall.vertices = {kOffset + Vec3{-60, -60, -30}, kOffset + Vec3{60, -60, 30},
                   kOffset + Vec3{0, 60, 0}};
  wall.triangles = {{0, 1, 2}};
  SceneLayer& wall_layer = scene.add_surface(wall);
  wall_layer.style.use_scalars = false;
  wall_layer.style.lit = false;
  wall_layer.style.colour = {0.0f, 1.0f, 0.0f};

  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  engine.set_samples(1);  // no blended edge pixels
  SceneRenderer renderer(engine);
  renderer.upload(scene);
  FrameSettings frame;
  frame.width = 480;
  frame.height = 360;
  const float aspect = float(frame.width) / float(frame.height);
  frame.camera.set_axes(scene.axes);
  frame.camera.set_view(view);
  frame.camera.fit(renderer.bounds(scene), aspect);
  frame.camera.zoom(zoom);
  renderer.draw(scene, frame);
  const Image image = engine.read_pixels();
  CHECK(engine.take_errors().empty());

  Agreement a;
  const PointSet& cloud =
      std::get<core::DatasetData>(document.at(document.ids(core::EntityKind::Dataset)[0]).data)
          .point_sets[0];
  const std::vector<double> radii = event_radii(cloud, size_law(cloud, events.of("events")));
  const bool parallel = frame.camera.orthographic();
  const float per_unit =
      0.5f * float(frame.height) /
      (parallel ? frame.camera.half_height() : std::tan(0.5f * frame.camera.vertical_fov()));
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const glm::vec3 c = engine.to_scene(cloud.positions[i]);
    const float depth = parallel ? 1.0f : glm::dot(c - frame.camera.eye(), frame.camera.forward());
    if (depth <= 0) continue;
    a.smallest = std::min(a.smallest, float(radii[i]) * per_unit / depth);
    a.largest = std::max(a.largest, float(radii[i]) * per_unit / depth);
  }
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (x < 160 && y > image.height - 160) continue;  // the axis triad
      const std::uint8_t* p = image.pixel(x, y);
      const Seen drawn = p[0] > 200 && p[1] < 60 && p[2] < 60   ? Seen::Event
                         : p[1] > 200 && p[0] < 60 && p[2] < 60 ? Seen::Wall
                                                                : Seen::Background;
      const Ray ray =
          pick_ray(frame.camera, engine.origin(), (x + 0.5f) / image.width * 2.0f - 1.0f,
                   1.0f - (y + 0.5f) / image.height * 2.0f, aspect);
      const std::optional<EventPick> event = pick_event(document, events, ray);
      const std::optional<PickHit> surface = pick(scene, ray);
      const Seen expected = event && (!surface || event->distance < surface->distance) ? Seen::Event
                            : surface                                                  ? Seen::Wall
                                      : Seen::Background;
      if (expected == Seen::Event || drawn == Seen::Event) ++a.event_pixels;
      if (expected != drawn) ++a.mismatches;
    }
  UNSCOPED_INFO("sphere radii " << a.smallest << " .. " << a.largest << " px, " << a.event_pixels
                                << " event pixels, " << a.mismatches << " differ");
  return a;
}

}  // namespace

TEST_CASE("impostor spheres cover the pixels whose ray hits the event first", "[egl]") {
  EventDisplayOptions uniform;
  uniform.defaults.size_by = EventSize::Uniform;  // one radius: each zoom one kind of drawing

  SECTION("sprites (2 to 16 px radius): ray against sphere, exact") {
    const Agreement a = compare(uniform, ViewPreset::Iso, 5.0f);
    CHECK(a.smallest >= 2.2f);
    CHECK(a.largest < 14.0f);
    REQUIRE(a.event_pixels > 500);
    CHECK(a.mismatches <= a.event_pixels / 100);  // edge pixels, float rounding
  }
  SECTION("quads (beyond 16 px), partly outside the picture, orthographic") {
    const Agreement a = compare(uniform, ViewPreset::North, 15.0f);
    CHECK(a.smallest >= 17.0f);
    REQUIRE(a.event_pixels > 1500);
    CHECK(a.mismatches <= a.event_pixels / 100);
  }
  SECTION("level of detail (under 2 px): round points at the sphere's front") {
    const Agreement a = compare(uniform, ViewPreset::Iso, 1.0f);
    CHECK(a.largest < 1.8f);
    REQUIRE(a.event_pixels > 40);
    // A point of the sphere's diameter, not its exact disc, and one depth.
    CHECK(a.mismatches <= a.event_pixels / 3);
  }
  SECTION("sizes by magnitude: every kind in one picture") {
    EventDisplayOptions by_magnitude;
    const Agreement a = compare(by_magnitude, ViewPreset::Iso, 5.0f);
    CHECK(a.smallest < 2.0f);
    CHECK(a.largest > 16.0f);
    REQUIRE(a.event_pixels > 1000);
    CHECK(a.mismatches <= a.event_pixels / 50);
  }
}
