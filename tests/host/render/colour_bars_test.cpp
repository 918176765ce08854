// One colour mapping per colour bar (issue: walls coloured 0-48 MPa beside a
// cutting plane's 2.6-31.9 MPa bar, so wall values read off the bar were off
// by up to 3x). Every layer showing a field uses exactly its bar's mapping,
// a second field gets a second bar, and a banded plane is contoured at the
// bar's own intervals.
#include "render/colour_bars.h"
#include "render/mock_engine.h"
#include "render/shapes.h"
#include "render/strength_colours.h"
#include "render/surface_mesh.h"
#include "render/visual_layers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

using namespace adit;
using namespace adit::render;

namespace {

bool same_mapping(const ScalarMapping& a, const ScalarMapping& b) {
  return a.map == b.map && a.min == b.min && a.max == b.max && a.bands == b.bands;
}

// Walls whose sigma1 runs from 0 (south pole) to 48 MPa (north pole), and
// strength factor from 0.5 to 2.5.
TriangleSurface walls() {
  TriangleSurface s = uv_sphere({0, 0, 0}, 4.0, 16, 32);
  s.name = "cavern";
  Field sigma1{"sigma1", FieldKind::Scalar, "MPa", {}}, sf{"strength_factor", FieldKind::Scalar, "", {}};
  for (Vec3 v : s.vertices) {
    sigma1.values.push_back(24.0 + 6.0 * v.z);
    sf.values.push_back(1.5 + 0.25 * v.z);
  }
  s.point_fields.set(sigma1);
  s.point_fields.set(sf);
  return s;
}

// A grid around the walls with a uniform stress plus a gradient: sigma1 on
// a plane through it spans a narrower range than the walls.
Grid3D grid() {
  Grid3D g;
  g.name = "box";
  g.origin = {-10, -10, -10};
  g.spacing = {1, 1, 1};
  g.dims = {21, 21, 21};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i)
        stress.values.insert(stress.values.end(), {10.0 + 0.4 * j, 8.0, 15.0 + 0.3 * i, 0.0, 0.0, 0.0});
  g.fields.set(stress);
  return g;
}

struct Fixture {
  core::PluginRegistry registry{{ADIT_BUILD_PLUGIN_DIR}};
  core::Document document;
  Fixture() {
    registry.rescan();
    core::DatasetData results;
    results.surfaces.push_back(walls());
    results.grids.push_back(grid());
    document.add("results", results);  // the analysis results dataset
  }
  Scene scene() {
    VisualLayerBuilder builder(registry);
    std::vector<std::string> errors;
    Scene s = scene_with_layers(document, builder, {}, errors);
    CHECK(errors.empty());
    return s;
  }
};

// Each scalar-coloured draw call of a frame and the bar drawn for its field
// have one mapping: a wall point's colour is the bar's colour for its value.
void check_frame_agrees(const Scene& scene) {
  MockEngine engine;
  SceneRenderer renderer(engine);
  renderer.upload(scene);
  renderer.draw(scene, FrameSettings{});
  std::size_t scalar_draws = 0;
  for (const MockEngine::Call& call : engine.last_frame()) {
    if (call.kind != MockEngine::CallKind::Mesh || !call.style.use_scalars) continue;
    ++scalar_draws;
    bool agrees = false;
    for (const MockEngine::Call& bar : engine.last_frame())
      agrees |= bar.kind == MockEngine::CallKind::ColourBar && same_mapping(bar.bar.mapping, call.style.scalars);
    CHECK(agrees);
  }
  CHECK(scalar_draws > 0);
}

}  // namespace

TEST_CASE("shared ranges: two layers of one field take the union and one bar", "[render][colour_bars]") {
  Scene scene;
  scene.add_surface(walls(), "sigma1");
  scene.layers.back().style.scalars = {ColourMapId::Viridis, 0.0f, 48.0f, 10};
  RenderGeometry plane;
  plane.triangle_meshes.push_back(surface_render_mesh(uv_sphere({20, 0, 0}, 1.0, 8, 16), ""));
  plane.triangle_meshes.back().scalars.assign(plane.triangle_meshes.back().positions.size(), 10.0f);
  plane.scalar_name = "sigma1";
  plane.scalar_unit = "MPa";
  plane.scalar_min = 2.6f;
  plane.scalar_max = 31.9f;
  scene.add_geometry(plane, "plane", 8);
  share_colour_bars(scene);
  REQUIRE(scene.colour_bars.size() == 1);
  const ColourBar& bar = scene.colour_bars.front();
  CHECK(bar.title == "sigma1");
  CHECK(bar.unit == "MPa");
  CHECK(bar.mapping.min == 0.0f);
  CHECK(bar.mapping.max == 48.0f);
  CHECK(bar.mapping.bands == 8);  // the plugin's bands are fixed in its scalars
  for (const SceneLayer& layer : scene.layers) CHECK(same_mapping(layer.style.scalars, bar.mapping));
}

TEST_CASE("result walls beside a cutting plane: one bar, the plane contoured at its intervals",
          "[render][colour_bars]") {
  Fixture f;
  REQUIRE(f.registry.find("adit.visualizer.cutting_plane"));  // built with the tests (add_dependencies)
  f.document.add("plane", layer_data(f.registry, parse_layer_spec(
                                                     "adit.visualizer.cutting_plane:field=sigma1,orientation=north-south,"
                                                     "positions=6,count=8")));
  const Scene scene = f.scene();
  REQUIRE(scene.colour_bars.size() == 1);
  const ScalarMapping& bar = scene.colour_bars.front().mapping;
  // The walls span 0-48 MPa; the plane alone would span about 15-29.
  CHECK(bar.min == Approx(0.0).margin(1e-3));
  CHECK(bar.max == Approx(48.0).margin(1e-3));
  CHECK(bar.bands == 8);
  std::size_t plane_values = 0;
  for (const SceneLayer& layer : scene.layers) {
    if (!layer.style.use_scalars) continue;
    INFO(layer.name);
    CHECK(same_mapping(layer.style.scalars, bar));
    if (layer.name != "plane") continue;
    // The plane keeps the true values and each triangle lies within one of
    // the bar's own bands, so the bands drawn are its contours.
    const RenderMesh& m = layer.mesh;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      double mean = 0;
      for (int c = 0; c < 3; ++c) mean += m.scalars[m.indices[t + c]] / 3.0;
      const double width = (double(bar.max) - bar.min) / bar.bands;
      const double band = std::floor((mean - bar.min) / width);
      for (int c = 0; c < 3; ++c) {
        const double v = m.scalars[m.indices[t + c]];
        CHECK(v >= bar.min + band * width - 1e-3);
        CHECK(v <= bar.min + (band + 1) * width + 1e-3);
      }
      ++plane_values;
    }
  }
  CHECK(plane_values > 0);
  check_frame_agrees(scene);
}

TEST_CASE("a second field shown gets a second bar, each layer mapped by its own", "[render][colour_bars]") {
  Fixture f;
  REQUIRE(f.registry.find("adit.visualizer.cutting_plane"));
  f.document.add("plane", layer_data(f.registry, parse_layer_spec(
                                                     "adit.visualizer.cutting_plane:field=sxx,orientation=plan,positions=0")));
  const Scene scene = f.scene();
  REQUIRE(scene.colour_bars.size() == 2);
  CHECK(scene.colour_bars[0].title == "sigma1");  // the walls come first
  CHECK(scene.colour_bars[1].title == "sxx");
  CHECK(scene.colour_bars[1].unit == "MPa");
  check_frame_agrees(scene);
}

TEST_CASE("bars are labelled at round numbers covering the values", "[render][colour_bars]") {
  auto rounded = [](float lo, float hi, int intervals) {
    const FieldRange r = round_range({"sigma1", "MPa", lo, hi}, intervals);
    CHECK(r.min <= lo);
    CHECK(r.max >= hi - 1e-4f * (hi - lo));
    return std::make_pair(r.min, r.max);
  };
  CHECK(rounded(23.8f, 52.5f, 10) == std::make_pair(23.0f, 53.0f));  // step 3
  CHECK(rounded(0.0f, 48.0f, 8) == std::make_pair(0.0f, 48.0f));    // already round: unchanged
  CHECK(rounded(2.6f, 31.9f, 8) == std::make_pair(2.0f, 34.0f));   // step 4
  CHECK(rounded(-0.4f, 2.3f, 8) == std::make_pair(-0.4f, 2.8f));    // step 0.4
  CHECK(rounded(12.0f, 12.5f, 5) == std::make_pair(12.0f, 12.5f));
  CHECK(rounded(0.0f, 10.0f, 8) == std::make_pair(0.0f, 10.0f));  // step 1.25
  CHECK(rounded(-10.0f, 10.0f, 5) == std::make_pair(-10.0f, 10.0f));  // step 4 from -10
  CHECK(rounded(0.0f, 48.00001f, 8) == std::make_pair(0.0f, 48.0f));  // float noise of a rounded range
  // Every tick of a rounded bar is a multiple of a quarter of its step's power of ten.
  for (auto [lo, hi] : {std::pair<float, float>{13.2f, 24.6f}, {-3.3e-4f, 7.1e-3f}, {4.2e5f, 9.9e5f}}) {
    const FieldRange r = round_range({"e", "", lo, hi}, 10);
    const double step = (double(r.max) - r.min) / 10;
    const double quarter_unit = 0.25 * std::pow(10.0, std::floor(std::log10(step)));
    for (int i = 0; i <= 10; ++i) {
      const double tick = (r.min + i * step) / quarter_unit;
      CHECK(std::abs(tick - std::round(tick)) < 1e-3);
    }
  }
}

namespace {

// Red well above blue: the warm half of the strength map.
bool warm(glm::vec3 c) { return c.r > c.b + 0.2f; }

}  // namespace

TEST_CASE("strength factor colours: SF = 1 is a band edge, below it warm, above it cool", "[render][colour_bars]") {
  for (int requested : {0, 3, 7, 8, 10, 12}) {
    INFO("requested " << requested);
    const ScalarMapping m = strength_factor_mapping(requested);
    CHECK(m.map == ColourMapId::Strength);
    CHECK(m.min == 0.0f);
    CHECK(m.max == 2.0f);
    // 1 is a band edge, and every edge a round number (steps 0.5, 0.25, 0.2).
    REQUIRE(m.bands % 2 == 0);
    const double step = 2.0 / m.bands;
    CHECK((step == 0.5 || step == 0.25 || step == 0.2));
    CHECK(warm(mapped_colour(m, 0.8f)));
    CHECK(warm(mapped_colour(m, 0.999f)));
    CHECK(warm(mapped_colour(m, 0.05f)));
    for (float cool : {1.0f, 1.2f, 1.9f, 5.0f}) {
      INFO("SF " << cool);
      CHECK_FALSE(warm(mapped_colour(m, cool)));
      CHECK(mapped_colour(m, cool).b > mapped_colour(m, cool).r);
    }
    // The edge at 1 is where warm turns cool: just below and at it differ.
    CHECK(mapped_colour(m, 0.999f) != mapped_colour(m, 1.0f));
  }
  CHECK(is_strength_factor("strength_factor"));
  CHECK(is_strength_factor("walls.strength_factor"));
  CHECK_FALSE(is_strength_factor("sigma1"));
  CHECK_FALSE(is_strength_factor("xstrength_factor"));
}

TEST_CASE("every layer showing strength factor uses the strength map over 0 to 2", "[render][colour_bars]") {
  Fixture f;
  REQUIRE(f.registry.find("adit.visualizer.wall_contours"));
  // The walls' SF spans 0.5 to 2.5: the bar still spans 0 to 2.
  f.document.add("sf walls", layer_data(f.registry, parse_layer_spec(
                                                        "adit.visualizer.wall_contours:field=strength_factor,count=10")));
  const Scene scene = f.scene();
  const ColourBar* bar = nullptr;
  for (const ColourBar& b : scene.colour_bars)
    if (b.title == "strength_factor") bar = &b;
  REQUIRE(bar);
  CHECK(bar->mapping.map == ColourMapId::Strength);
  CHECK(bar->mapping.min == 0.0f);
  CHECK(bar->mapping.max == 2.0f);
  CHECK(bar->mapping.bands == 10);
  std::size_t shown = 0;
  for (const SceneLayer& layer : scene.layers)
    if (layer.style.use_scalars && layer.field == "strength_factor") {
      CHECK(same_mapping(layer.style.scalars, bar->mapping));
      ++shown;
    }
  CHECK(shown > 0);
  check_frame_agrees(scene);
  // Result walls coloured by strength factor directly, whatever map they had.
  Scene direct;
  direct.add_surface(walls(), "strength_factor");
  direct.layers.back().style.scalars = {ColourMapId::Viridis, 0.5f, 2.5f, 0};
  share_colour_bars(direct);
  REQUIRE(direct.colour_bars.size() == 1);
  CHECK(direct.colour_bars[0].mapping.map == ColourMapId::Strength);
  CHECK(direct.colour_bars[0].mapping.bands == 8);
  CHECK(same_mapping(direct.layers[0].style.scalars, direct.colour_bars[0].mapping));
}
