// The layer builder keeps one copy of the datasets, with derived scalars
// stored in it, between rebuilds (a plane sweep): the planes it builds must
// be exactly what the plugin builds from the datasets directly, and new
// data must be seen even without a call to inputs_changed().
#include "render/colour_bars.h"
#include "render/visual_layers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace adit;
using namespace adit::render;

namespace {

// A grid of a rotating stress tensor, so sigma1 is not any one component.
Grid3D stress_grid(double scale) {
  Grid3D g;
  g.name = "box";
  g.origin = {5e5, 7e6, -300};
  g.spacing = {2, 2, 2};
  g.dims = {9, 8, 7};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const double a = 0.3 * i + 0.2 * j - 0.1 * k;
        stress.values.insert(stress.values.end(),
                             {scale * (20 + 5 * std::cos(a)), scale * (12 + 3 * std::sin(a)), scale * (15 + k),
                              scale * 4 * std::sin(2 * a), scale * 0.5 * j, scale * 0.2 * i});
      }
  g.fields.set(stress);
  return g;
}

const RenderMesh& first_plane(const Scene& scene) {
  for (const SceneLayer& layer : scene.layers)
    if (layer.name == "plane") return layer.mesh;
  FAIL("no plane layer in the scene");
  return scene.layers.front().mesh;
}

}  // namespace

TEST_CASE("a swept plane built from the cached input equals the plugin's own plane", "[render][layers]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  REQUIRE(registry.find("adit.visualizer.cutting_plane"));  // built with the tests (add_dependencies)
  core::Document document;
  core::DatasetData results;
  results.grids.push_back(stress_grid(1.0));
  const core::EntityId data_id = document.add("results", results);
  const core::EntityId plane_id = document.add(
      "plane", layer_data(registry, parse_layer_spec("adit.visualizer.cutting_plane:field=sigma1,orientation=north-south,positions=5e5")));
  VisualLayerBuilder builder(registry);
  std::vector<std::string> errors;

  auto direct = [&](const core::DatasetData& data, const ParamValues& params) {
    VisualInput input;
    input.grids = data.grids;
    SilentProgress progress;
    return registry.create<Visualizer>("adit.visualizer.cutting_plane")->build(input, params, progress);
  };
  // Sweep: each position is rebuilt from the builder's one copy; the scene's
  // plane must equal the plugin's own build over the colour bar's range
  // (positions exactly; the scene keeps the scalars as given).
  for (const char* position : {"500004", "500009.5", "500013"}) {
    core::VisualLayerData layer = std::get<core::VisualLayerData>(document.at(plane_id).data);
    layer.parameters.set("positions", std::string(position));
    document.set_data(plane_id, layer);
    const Scene scene = scene_with_layers(document, builder, {}, errors);
    REQUIRE(errors.empty());
    REQUIRE(scene.colour_bars.size() == 1);
    ParamValues over_bar = layer.parameters;
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(scene.colour_bars[0].mapping.min));
    over_bar.set("min", std::string(text));
    std::snprintf(text, sizeof text, "%.9g", double(scene.colour_bars[0].mapping.max));
    over_bar.set("max", std::string(text));
    const RenderGeometry expected = direct(results, over_bar);
    REQUIRE(expected.triangle_meshes.size() == 1);
    const RenderMesh& got = first_plane(scene);
    CHECK(got.positions == expected.triangle_meshes[0].positions);
    CHECK(got.scalars == expected.triangle_meshes[0].scalars);
    CHECK(got.indices == expected.triangle_meshes[0].indices);
    CHECK(got.indices.size() > 100);
  }

  // New data through set_data, no inputs_changed(): the range follows
  // (sigma1 scales with the tensor), rounded as the plugin's own range is.
  const ParamValues& params = std::get<core::VisualLayerData>(document.at(plane_id).data).parameters;
  auto bar_of = [&](const RenderGeometry& g) {
    return round_range({g.scalar_name, g.scalar_unit, g.scalar_min, g.scalar_max},
                       int(params.integer("count")));
  };
  CHECK(scene_with_layers(document, builder, {}, errors).colour_bars.at(0).mapping.max ==
        bar_of(direct(results, params)).max);
  results.grids[0] = stress_grid(2.0);
  document.set_data(data_id, results);
  const Scene scene = scene_with_layers(document, builder, {}, errors);
  REQUIRE(scene.colour_bars.size() == 1);
  const FieldRange doubled = bar_of(direct(results, params));
  CHECK(doubled.max > 40.0f);  // twice the first grid's sigma1 (about 23 MPa)
  CHECK(scene.colour_bars.front().mapping.min == doubled.min);
  CHECK(scene.colour_bars.front().mapping.max == doubled.max);
}

TEST_CASE("a derived scalar is stored in the grids only for layers that read a grid", "[render][layers]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  REQUIRE(registry.find("adit.visualizer.wall_contours"));
  REQUIRE(registry.find("adit.visualizer.cutting_plane"));
  core::Document document;
  core::DatasetData results;
  results.grids.push_back(stress_grid(1.0));
  document.add("results", results);
  document.add("walls", layer_data(registry, parse_layer_spec("adit.visualizer.wall_contours:field=sigma1")));
  VisualLayerBuilder builder(registry);
  std::vector<std::string> errors;
  scene_with_layers(document, builder, {}, errors);  // no walls in the results: the layer says so
  REQUIRE(builder.cached_input());
  CHECK_FALSE(builder.cached_input()->grids.front().fields.find("sigma1"));  // walls only: not stored

  document.add("plane", layer_data(registry, parse_layer_spec("adit.visualizer.cutting_plane:orientation=plan,positions=-294")));
  errors.clear();
  const Scene scene = scene_with_layers(document, builder, {}, errors);
  REQUIRE(errors.empty());
  CHECK(first_plane(scene).indices.size() > 100);
  REQUIRE(builder.cached_input());
  const Field* stored = builder.cached_input()->grids.front().fields.find("sigma1");
  REQUIRE(stored);
  CHECK(stored->values.size() == builder.cached_input()->grids.front().point_count());
}
