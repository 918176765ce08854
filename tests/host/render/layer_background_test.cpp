// Visual layers built in the background (the desktop program): a
// visualizer that never returns leaves the caller and the other layers
// alone, is reported as not responding, stops holding up pictures after the
// builder's patience and can be abandoned; one that throws fails its layer
// with the plugin named; a swept plane shows its last finished build until
// the newest position is built, and ends exactly where a direct build is.
#include "render/visual_layers.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

using namespace adit;
using namespace adit::render;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

// The faulty visualizers' library alone in a folder of the test case's own.
struct FaultyFolder {
  fs::path path;
  FaultyFolder() {
    std::string pattern = (fs::temp_directory_path() / "adit-layer-background-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path = pattern;
    fs::copy_file(ADIT_FAULTY_RUNTIME_PLUGIN, path / "faulty_runtime_plugin.so");
  }
  ~FaultyFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

Grid3D stress_grid() {
  Grid3D g;
  g.name = "box";
  g.origin = {0, 0, 0};
  g.spacing = {1, 1, 1};
  g.dims = {12, 10, 8};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const double a = 0.3 * i + 0.2 * j - 0.1 * k;
        stress.values.insert(stress.values.end(),
                             {20 + 5 * std::cos(a), 12 + 3 * std::sin(a), 15.0 + k,
                              4 * std::sin(2 * a), 0.5 * j, 0.2 * i});
      }
  g.fields.set(stress);
  return g;
}

const SceneLayer* layer_named(const Scene& scene, const std::string& name) {
  for (const SceneLayer& layer : scene.layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

// Polls like the desktop program's frames until `done` or the time is up.
template <class Done>
bool within(std::chrono::milliseconds limit, Done done) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

}  // namespace

TEST_CASE("a hanging visualizer in the background leaves the caller and the other layers alone",
          "[render][layers][faulty]") {
  FaultyFolder faulty;
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR, faulty.path.string()});
  registry.rescan();
  REQUIRE(registry.find("adit.visualizer.cutting_plane"));
  REQUIRE(registry.find("test.visualizer.hanging"));
  REQUIRE(registry.find("test.visualizer.throwing"));
  core::Document document;
  core::DatasetData results;
  results.grids.push_back(stress_grid());
  document.add("results", results);
  document.add("plane",
               layer_data(registry, parse_layer_spec("adit.visualizer.cutting_plane:positions=3")));
  const core::EntityId hang =
      document.add("hang", layer_data(registry, parse_layer_spec("test.visualizer.hanging")));
  document.add("throw", layer_data(registry, parse_layer_spec("test.visualizer.throwing")));

  VisualLayerBuilder builder(registry);
  builder.set_background(true, 2000ms);  // long enough for the plane on a loaded machine
  builder.set_silence_limit(300ms);
  builder.set_patience(900ms);
  std::vector<std::string> errors;
  const auto start = std::chrono::steady_clock::now();
  Scene scene = scene_with_layers(document, builder, {}, errors);
  // The hanging build costs the caller no more than the wait it was given.
  CHECK(std::chrono::steady_clock::now() - start < 2500ms);
  const SceneLayer* plane = layer_named(scene, "plane");
  REQUIRE(plane);
  CHECK(plane->mesh.indices.size() > 30);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "layer 'throw' (test.visualizer.throwing): build failed on purpose");
  CHECK_FALSE(layer_named(scene, "hang"));
  CHECK_FALSE(layer_named(scene, "throw"));

  CHECK(builder.status(hang).state != LayerBuildState::Idle);
  CHECK(builder.building());  // a picture waits for it, for now
  // The desktop program's frames: what finished is shown at the next one.
  std::vector<std::string> said;
  auto frame = [&] {
    const VisualLayerBuilder::News news = builder.poll();
    for (const std::string& message : news.not_responding) said.push_back(message);
    if (news.finished) {
      std::vector<std::string> more;
      scene = scene_with_layers(document, builder, {}, more);
      CHECK(more.empty());
    }
  };
  REQUIRE(within(3000ms, [&] {
    frame();
    return !said.empty();
  }));
  REQUIRE(said.size() == 1);
  CHECK_THAT(said[0], Catch::StartsWith("layer 'hang' (test.visualizer.hanging): not responding"));
  CHECK(builder.status(hang).state == LayerBuildState::NotResponding);
  // Past its patience a picture goes on without it.
  REQUIRE(within(3000ms, [&] {
    frame();
    return !builder.building();
  }));
  CHECK(said.size() == 1);  // said once
  CHECK(builder.stuck_layers() ==
        std::vector<std::string>{"layer 'hang' (test.visualizer.hanging)"});

  // Rebuilding meanwhile starts no second build, reports nothing twice and
  // does not wait for the build that hangs again.
  errors.clear();
  const auto again = std::chrono::steady_clock::now();
  scene = scene_with_layers(document, builder, {}, errors);
  CHECK(std::chrono::steady_clock::now() - again < 1000ms);
  CHECK(errors.empty());
  CHECK(layer_named(scene, "plane"));

  const std::string message = builder.abandon(hang);
  CHECK_THAT(message, Catch::StartsWith("layer 'hang' (test.visualizer.hanging): abandoned after"));
  CHECK(builder.status(hang).state == LayerBuildState::Idle);
  CHECK(builder.stuck_layers().empty());
  CHECK(builder.abandon(hang).empty());  // nothing runs any more
  errors.clear();
  scene = scene_with_layers(document, builder, {}, errors);
  CHECK(errors.empty());  // the caller reported the abandonment
  CHECK(builder.status(hang).state ==
        LayerBuildState::Idle);  // not started again for the same data
  CHECK(layer_named(scene, "plane"));
}

TEST_CASE("a swept plane shows its last finished build and ends on the newest position",
          "[render][layers]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  REQUIRE(registry.find("adit.visualizer.cutting_plane"));
  core::Document document;
  core::DatasetData results;
  results.grids.push_back(stress_grid());
  document.add("results", results);
  const core::EntityId plane_id = document.add(
      "plane",
      layer_data(registry, parse_layer_spec("adit.visualizer.cutting_plane:positions=0.5")));
  auto scene_at = [&](VisualLayerBuilder& builder, double position) {
    core::VisualLayerData layer = std::get<core::VisualLayerData>(document.at(plane_id).data);
    layer.parameters.set("positions", std::to_string(position));
    document.set_data(plane_id, layer);
    std::vector<std::string> errors;
    Scene scene = scene_with_layers(document, builder, {}, errors);
    CHECK(errors.empty());
    return scene;
  };

  VisualLayerBuilder background(registry);
  background.set_background(true, 0ms);  // never waits: every frame shows what is finished
  bool seen = false;
  int frames_with_plane = 0;
  for (int step = 0; step <= 40; ++step) {
    const Scene scene = scene_at(background, 0.5 + 0.15 * step);
    const bool has_plane = layer_named(scene, "plane") != nullptr;
    // Once a plane was shown, every later frame shows one (no flicker).
    if (seen) CHECK(has_plane);
    seen = seen || has_plane;
    frames_with_plane += has_plane ? 1 : 0;
    std::this_thread::sleep_for(16ms);  // a frame at 60 Hz
  }
  // Frames go on (each collects what finished and starts the newest request).
  REQUIRE(within(10000ms, [&] {
    std::vector<std::string> errors;
    scene_with_layers(document, background, {}, errors);
    return !background.building();
  }));
  const Scene last = scene_at(background, 0.5 + 0.15 * 40);
  CHECK(frames_with_plane > 0);

  VisualLayerBuilder direct(registry);  // builds before it returns
  const Scene expected = scene_at(direct, 0.5 + 0.15 * 40);
  const SceneLayer* got = layer_named(last, "plane");
  const SceneLayer* want = layer_named(expected, "plane");
  REQUIRE(got);
  REQUIRE(want);
  CHECK(got->mesh.positions == want->mesh.positions);
  CHECK(got->mesh.scalars == want->mesh.scalars);
  CHECK(got->mesh.indices == want->mesh.indices);
  REQUIRE(last.colour_bars.size() == 1);
  REQUIRE(expected.colour_bars.size() == 1);
  CHECK(last.colour_bars[0].mapping.min == expected.colour_bars[0].mapping.min);
  CHECK(last.colour_bars[0].mapping.max == expected.colour_bars[0].mapping.max);
}
