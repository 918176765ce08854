// Pictures of mesh-check highlights and of colour by quality through EGL
// surfaceless (no X display): the highlight colours and the quality colours
// must appear where the defects and the poor triangles are. The PNGs are
// kept in the build tree for a person to look at.
#include "picture_checks.h"

#include "core/document/document.h"
#include "meshcheck/defect_list.h"
#include "render/check_highlights.h"
#include "render/document_scene.h"
#include "render/offscreen_render.h"
#include "render/shapes.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::render;
using adit::render::testing::coverage;

namespace {

// Pixels close to a colour (each channel within `tolerance` of 0..255).
int pixels_like(const Image& image, glm::vec3 colour, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      bool near = true;
      for (int k = 0; k < 3; ++k) near &= std::abs(int(p[k]) - int(colour[k] * 255)) <= tolerance;
      count += near;
    }
  return count;
}

// The two quality tests' document: a drift whose long faces are poor (aspect
// ratio 7.1, minimum angle 7.1 degrees) and a well-shaped chamber north of
// it, coloured by `measure`.
Scene quality_scene(QualityMeasure measure) {
  core::Document document;
  core::ExcavationData drift, chamber;
  drift.mesh = box_surface({0, 0, 0}, {12, 1.5, 1.5});
  chamber.mesh = uv_sphere({6, 6, 0}, 3, 12, 24);
  document.add("drift", drift);
  document.add("chamber", chamber);
  SceneOptions scene_options;
  scene_options.quality = measure;
  return scene_from_document(document, scene_options);
}

// Seen in plan at 640 x 400, kept as `png` in the build tree.
Image plan_picture(const Scene& scene, const std::string& png) {
  PictureOptions options;
  options.width = 640;
  options.height = 400;
  options.view = ViewPreset::Plan;
  const Image image = render_picture(scene, options);
  write_png(image, png);
  return image;
}

}  // namespace

TEST_CASE("mesh-check highlights show in the picture", "[egl][check]") {
  TriangleSurface open_box = box_surface({0, 0, 0}, {8, 4, 4});
  open_box.name = "stope";
  open_box.triangles.erase(open_box.triangles.begin() + 4);  // a hole in a side wall
  TriangleSurface drift = box_surface({6, 1, 1}, {14, 3, 3});
  drift.name = "drift";
  const std::vector<TriangleSurface> surfaces{open_box, drift};
  const core::DefectList defects = core::defect_list(core::check_mesh(surfaces), surfaces);
  REQUIRE(defects.groups.size() >= 2);  // open edges and intersections

  Scene scene;
  for (const TriangleSurface& s : surfaces) scene.add_surface(s).style.colour = {0.62f, 0.64f, 0.66f};
  std::size_t intersection = 0;
  while (defects.rows[intersection].kind != core::DefectKind::Intersection) ++intersection;
  const CheckHighlightColours colours;
  for (SceneLayer& layer : check_highlight_layers(defects, surfaces, intersection, colours))
    scene.layers.push_back(std::move(layer));

  PictureOptions options;
  options.width = 640;
  options.height = 400;
  const Image image = render_picture(scene, options);
  write_png(image, ADIT_BINARY_DIR "/tests/check_highlights.png");
  CHECK(coverage(image, 0, 0, image.width, image.height).fraction > 0.1);
  // Lines 4-6 px wide along several edges of about 100 px: well over 100
  // pixels each (lit overlay triangles vary in shade, the lines do not).
  CHECK(pixels_like(image, colours.edges, 40) > 100);
  CHECK(pixels_like(image, colours.selected, 40) > 100);
}

TEST_CASE("colour by quality: poor triangles red, good ones blue, with the bar", "[egl][quality]") {
  const Scene scene = quality_scene(QualityMeasure::AspectRatio);
  const Image image = plan_picture(scene, ADIT_BINARY_DIR "/tests/check_quality.png");
  // Lit colours vary with the light: count reddish and bluish pixels.
  int red = 0, blue = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width * 3 / 4; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      red += p[0] > 120 && p[0] > p[2] + 60;
      blue += p[2] > 120 && p[2] > p[0] + 40;
    }
  CHECK(red > 2000);
  CHECK(blue > 2000);
}

TEST_CASE("colour by minimum angle: slivers dark, good triangles bright", "[egl][quality]") {
  const Scene scene = quality_scene(QualityMeasure::MinAngle);  // the drift's 7.1 degrees: under 16.8
  REQUIRE(scene.colour_bars.size() == 1);
  CHECK(scene.colour_bars.front().title == "min angle (limit 16.8 deg)");

  const Image image = plan_picture(scene, ADIT_BINARY_DIR "/tests/check_quality_min_angle.png");
  // Inferno's first band is near black-purple, its upper bands red-orange
  // and yellow. The drift's top face is seen in plan: a strip of dark pixels
  // in the picture's lower part (below the chamber, which is north).
  int dark = 0, bright = 0;
  for (int y = image.height / 2; y < image.height; ++y)
    for (int x = image.width / 8; x < image.width * 5 / 8; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      dark += p[0] < 90 && p[1] < 40 && p[2] > 40 && p[2] < 130;
    }
  for (int y = 0; y < image.height / 2; ++y)
    for (int x = 0; x < image.width * 3 / 4; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      bright += p[0] > 150 && p[2] < 120;  // inferno's red, orange and yellow
    }
  CHECK(dark > 1000);
  CHECK(bright > 1000);
}
