// Samples per pixel of the OpenGL engine through EGL surfaceless: one
// sample really turns multisampling off (every pixel is either the face or
// the background, none a blend of the two), four blend the edges, and
// switching between them keeps the last picture and the opaque depth the
// transparent pass tests against.
#include "render/gl_engine.h"
#include "render/offscreen_context.h"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace adit;
using namespace adit::render;

namespace {

// A triangle with slanted edges in the plane z = height, seen in plan.
RenderMesh slanted_triangle(double height) {
  RenderMesh m;
  m.positions = {{-6.0, -5.0, height}, {7.0, -3.5, height}, {-1.5, 6.0, height}};
  m.indices = {0, 1, 2};
  return m;
}

// A 12 x 12 square in the plane z = height.
RenderMesh square(double height) {
  RenderMesh m;
  for (double y : {-6.0, 6.0})
    for (double x : {-6.0, 6.0}) m.positions.push_back({x, y, height});
  m.indices = {0, 1, 3, 0, 3, 2};
  return m;
}

DrawStyle flat(glm::vec3 colour, float opacity = 1.0f) {
  DrawStyle style;
  style.use_scalars = false;
  style.lit = false;  // exact colours
  style.colour = colour;
  style.opacity = opacity;
  return style;
}

// Framed on both meshes (their union also sets the near and far planes).
FrameSettings plan_frame(const GlEngine& engine, MeshId a, MeshId b) {
  Bounds bounds = engine.bounds(a);
  bounds.add(engine.bounds(b));
  FrameSettings frame;
  frame.width = 120;
  frame.height = 120;
  frame.camera.set_view(ViewPreset::Plan);
  frame.camera.fit(bounds, 1.0f);
  frame.scene_bounds = bounds;
  return frame;
}

Image draw(GlEngine& engine, const FrameSettings& frame,
           const std::vector<std::pair<MeshId, DrawStyle>>& items) {
  engine.begin_frame(frame);
  for (const auto& [mesh, style] : items) engine.draw(mesh, style);
  engine.end_frame();
  return engine.read_pixels();
}

bool same_colour(const std::uint8_t* a, const std::uint8_t* b, int tolerance = 1) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
  return true;
}

// Pixels that are neither pure red nor the background of the same pixel.
int blended_pixels(const Image& picture, const Image& background) {
  const std::uint8_t red[] = {255, 0, 0};
  int count = 0;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x) {
      const std::uint8_t* p = picture.pixel(x, y);
      if (!same_colour(p, red) && !same_colour(p, background.pixel(x, y))) ++count;
    }
  return count;
}

}  // namespace

TEST_CASE("one sample per pixel draws hard edges, four blend them", "[egl][multisampling]") {
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  const MeshId triangle = engine.upload_triangles(slanted_triangle(0.0));
  const MeshId frame_square = engine.upload_triangles(square(-1.0));  // only to frame the camera
  const FrameSettings frame = plan_frame(engine, triangle, frame_square);

  engine.set_samples(1);
  REQUIRE(engine.samples() == 1);
  const Image background = draw(engine, frame, {});
  const Image hard = draw(engine, frame, {{triangle, flat({1, 0, 0})}});
  engine.set_samples(4);
  const int samples = engine.samples();
  const Image smooth = draw(engine, frame, {{triangle, flat({1, 0, 0})}});
  REQUIRE(engine.take_errors().empty());

  // The triangle's three edges cross about 40 pixel rows each; at one
  // sample none of those pixels may be a blend (Mesa rounds a multisample
  // request for one sample up to four, which blends them all).
  CHECK(blended_pixels(hard, background) == 0);
  if (samples > 1) CHECK(blended_pixels(smooth, background) > 40);
  // Away from the edges both agree exactly: the triangle's centre is red.
  CHECK(same_colour(hard.pixel(60, 62), smooth.pixel(60, 62), 0));
}

TEST_CASE("changing the sample count keeps the last picture", "[egl][multisampling]") {
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  const MeshId triangle = engine.upload_triangles(slanted_triangle(0.0));
  const FrameSettings frame = plan_frame(engine, triangle, engine.upload_triangles(square(-1.0)));
  const Image drawn = draw(engine, frame, {{triangle, flat({1, 0, 0})}});
  engine.set_samples(1);
  const Image kept = engine.read_pixels();
  CHECK(kept.rgba == drawn.rgba);
  engine.set_samples(4);
  CHECK(engine.read_pixels().rgba == drawn.rgba);
}

TEST_CASE("a transparent layer behind an opaque one is hidden at any sample count",
          "[egl][multisampling]") {
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  // Seen from above: an opaque red triangle at z = 2 over a half-transparent
  // blue square at z = 0.
  const MeshId triangle = engine.upload_triangles(slanted_triangle(2.0));
  const MeshId blue = engine.upload_triangles(square(0.0));
  const FrameSettings frame = plan_frame(engine, triangle, blue);
  for (int samples : {1, 4, 1}) {
    INFO(samples << " samples per pixel");
    engine.set_samples(samples);
    const Image picture =
        draw(engine, frame, {{triangle, flat({1, 0, 0})}, {blue, flat({0, 0, 1}, 0.5f)}});
    REQUIRE(engine.take_errors().empty());
    // Inside the triangle the opaque red hides the square entirely; the
    // square's corner, outside the triangle, shows blue over the background.
    write_png(picture,
              ADIT_BINARY_DIR "/tests/multisampling_hidden_" + std::to_string(samples) + ".png");
    const std::uint8_t* inside = picture.pixel(60, 62);
    CHECK(int(inside[0]) >= 254);
    CHECK(int(inside[2]) <= 1);
    const std::uint8_t* corner = picture.pixel(96, 24);
    CHECK(int(corner[2]) > int(corner[0]) + 60);
  }
}
