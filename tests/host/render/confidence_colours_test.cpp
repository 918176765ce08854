// Velocity with confidence: the HSV mapping on known values, the mean
// corner confidence of a cell, and a banded plane recoloured by it.
#include "render/confidence_colours.h"
#include "render/confidence_layers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;

namespace {

void check_colour(glm::vec3 got, glm::vec3 expected) {
  INFO("got " << got.r << " " << got.g << " " << got.b << ", expected " << expected.r << " " << expected.g << " "
              << expected.b);
  CHECK(got.r == Approx(expected.r).margin(1e-6));
  CHECK(got.g == Approx(expected.g).margin(1e-6));
  CHECK(got.b == Approx(expected.b).margin(1e-6));
}

}  // namespace

TEST_CASE("hsv_to_rgb on the primaries, the secondaries, grey and white") {
  check_colour(hsv_to_rgb(0, 1, 1), {1, 0, 0});
  check_colour(hsv_to_rgb(60, 1, 1), {1, 1, 0});
  check_colour(hsv_to_rgb(120, 1, 1), {0, 1, 0});
  check_colour(hsv_to_rgb(180, 1, 1), {0, 1, 1});
  check_colour(hsv_to_rgb(240, 1, 1), {0, 0, 1});
  check_colour(hsv_to_rgb(300, 1, 1), {1, 0, 1});
  check_colour(hsv_to_rgb(360, 1, 1), {1, 0, 0});
  check_colour(hsv_to_rgb(-60, 1, 1), {1, 0, 1});
  check_colour(hsv_to_rgb(30, 1, 1), {1, 0.5f, 0});  // orange, halfway red to yellow
  check_colour(hsv_to_rgb(200, 0, 1), {1, 1, 1});
  check_colour(hsv_to_rgb(200, 0, 0.25f), {0.25f, 0.25f, 0.25f});
  check_colour(hsv_to_rgb(240, 0.5f, 1), {0.5f, 0.5f, 1});
}

TEST_CASE("the contour interval picks the hue, cycling through six, and confidence the saturation") {
  CHECK(contour_interval(5000, 5000, 100) == 0);
  CHECK(contour_interval(5099.9, 5000, 100) == 0);
  CHECK(contour_interval(5100, 5000, 100) == 1);
  CHECK(contour_interval(4999, 5000, 100) == -1);
  const glm::vec3 hues[6] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 1}};
  for (int interval = -6; interval < 12; ++interval) {
    INFO("interval " << interval);
    check_colour(confidence_fill(interval, 1.0), hues[((interval % 6) + 6) % 6]);
    check_colour(confidence_fill(interval, 0.0), {1, 1, 1});
  }
  check_colour(confidence_fill(0, 0.5), {1, 0.5f, 0.5f});  // half-saturated red: pink
  check_colour(confidence_fill(2, 0.25), {0.75f, 1, 0.75f});
  check_colour(confidence_fill(4, 2.0), {0, 0, 1});        // clamped to 1
  check_colour(confidence_fill(4, -1.0), {1, 1, 1});       // clamped to 0
  check_colour(confidence_fill(4, std::nan("")), {1, 1, 1});
  check_colour(confidence_line(0.0), {1, 1, 1});  // no line to see on white
  check_colour(confidence_line(1.0), {0.1f, 0.1f, 0.1f});
}

namespace {

// 3 x 3 x 2 points, confidence = i (0, 1, 2) / 2 with one NaN corner.
Grid3D confidence_grid() {
  Grid3D grid;
  grid.origin = {1000000, 6000000, -400};
  grid.spacing = {10, 10, 20};
  grid.dims = {3, 3, 2};
  Field confidence{"confidence", FieldKind::Scalar, "", {}};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) confidence.values.push_back(i / 2.0);
  confidence.values[grid.index(2, 2, 1)] = std::nan("");
  grid.fields.fields.push_back(confidence);
  return grid;
}

}  // namespace

TEST_CASE("mean corner confidence: the cell's 8 corners, NaN left out, outside the grid NaN") {
  const Grid3D grid = confidence_grid();
  const Field& c = grid.fields.fields[0];
  // Cell (0, 0, 0): corners at i = 0 and 1: mean 0.25, anywhere in the cell.
  CHECK(mean_corner_confidence(grid, c, {1000002, 6000003, -395}) == Approx(0.25));
  CHECK(mean_corner_confidence(grid, c, {1000009.9, 6000019.9, -381}) == Approx(0.25));
  // Cell (1, 1, 0): corners at i = 1 and 2, one NaN: (4 * 0.5 + 3 * 1) / 7.
  CHECK(mean_corner_confidence(grid, c, {1000015, 6000015, -390}) == Approx(5.0 / 7.0));
  // The far faces belong to the last cell.
  CHECK(mean_corner_confidence(grid, c, {1000020, 6000000, -400}) == Approx(0.75));
  CHECK(std::isnan(mean_corner_confidence(grid, c, {1000020.5, 6000000, -400})));
  CHECK(std::isnan(mean_corner_confidence(grid, c, {1000010, 6000010, -300})));
}

TEST_CASE("a banded plane is regrouped into flat layers of its intervals' hues at their cells' confidence") {
  const Grid3D grid = confidence_grid();
  Scene scene;
  SceneLayer plane;
  plane.name = "velocity plan";
  plane.kind = LayerKind::Triangles;
  plane.field = "velocity";
  plane.style.use_scalars = true;
  plane.style.scalars = {ColourMapId::Viridis, 5000.0f, 5600.0f, 6};  // 100 m/s intervals
  // Two triangles at z = -390: one in cell i = 0 (confidence 0.25) in the
  // 5000-5100 interval (red), one in cell i = 1 (5/7 -> 0.7) in 5200-5300 (green).
  plane.mesh.positions = {{1000001, 6000001, -390}, {1000008, 6000001, -390}, {1000001, 6000008, -390},
                          {1000011, 6000011, -390}, {1000018, 6000011, -390}, {1000011, 6000018, -390}};
  plane.mesh.scalars = {5010, 5050, 5090, 5210, 5250, 5290};
  plane.mesh.indices = {0, 1, 2, 3, 4, 5};
  scene.layers.push_back(plane);
  SceneLayer other;
  other.name = "walls";
  other.field = "sigma1";
  other.mesh.positions = {{0, 0, 0}};
  other.mesh.scalars = {1};
  scene.layers.push_back(other);
  scene.colour_bars = {{{ColourMapId::Viridis, 5000, 5600, 6}, "velocity", "m/s"},
                       {{ColourMapId::Viridis, 0, 1, 4}, "sigma1", "MPa"}};

  colour_by_confidence(scene, "velocity plan", {&grid}, "confidence");

  std::vector<const SceneLayer*> parts;
  for (const SceneLayer& layer : scene.layers)
    if (layer.name == "velocity plan") parts.push_back(&layer);
  REQUIRE(parts.size() == 2);
  for (const SceneLayer* part : parts) {
    CHECK_FALSE(part->style.use_scalars);
    CHECK(part->mesh.indices.size() == 3);
  }
  // Ordered by interval: red at saturation 0.3 (0.25 rounded to tenths), then green at 0.7.
  check_colour(parts[0]->style.colour, {1, 0.7f, 0.7f});
  CHECK(parts[0]->mesh.positions[0] == Vec3{1000001, 6000001, -390});
  check_colour(parts[1]->style.colour, {0.3f, 1, 0.3f});
  // The velocity bar went (its map no longer applies); sigma1's stays, and
  // the hues and saturations get their legend, over the plane's intervals.
  REQUIRE(scene.colour_bars.size() == 2);
  CHECK(scene.colour_bars[0].title == "sigma1");
  CHECK_FALSE(scene.colour_bars[0].hue_confidence);
  const ColourBar& legend = scene.colour_bars[1];
  CHECK(legend.hue_confidence);
  CHECK(legend.title == "velocity");
  CHECK(legend.confidence == "confidence");
  CHECK(legend.mapping.min == 5000.0f);
  CHECK(legend.mapping.max == 5600.0f);
  CHECK(legend.mapping.bands == 6);
  // Once per field, however often the scene is recoloured.
  colour_by_confidence(scene, "velocity plan", {&grid}, "confidence");
  CHECK(scene.colour_bars.size() == 2);
}
