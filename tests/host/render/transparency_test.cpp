// Order-independent transparency through EGL surfaceless: two transparent
// quads that cross each other (so neither is in front everywhere, and their
// bounding boxes share a centre) look the same whichever is submitted
// first, and the nearer one dominates on each side of the crossing.
#include "render/gl_engine.h"
#include "render/offscreen_context.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

using namespace adit;
using namespace adit::render;

namespace {

// A 10 x 10 quad around the origin, tilted about the x axis: z = slope * y.
RenderMesh tilted_quad(double slope) {
  RenderMesh m;
  for (double y : {-5.0, 5.0})
    for (double x : {-5.0, 5.0}) m.positions.push_back({x, y, slope * y});
  m.indices = {0, 1, 3, 0, 3, 2};
  return m;
}

DrawStyle flat(glm::vec3 colour) {
  DrawStyle style;
  style.use_scalars = false;
  style.lit = false;  // the colours stay exact, so the mix can be checked
  style.colour = colour;
  style.opacity = 0.5f;
  return style;
}

struct Pictures {
  Image red_first, blue_first, background;
};

// Seen in plan (north up): for y > 0 (the upper half of the picture) the
// red quad (z = +0.6 y) is nearer; for y < 0 the blue one (z = -0.6 y).
Pictures render_both_orders(int samples) {
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  engine.set_samples(samples);
  const MeshId red = engine.upload_triangles(tilted_quad(0.6));
  const MeshId blue = engine.upload_triangles(tilted_quad(-0.6));
  FrameSettings frame;
  frame.width = 160;
  frame.height = 160;
  frame.camera.set_view(ViewPreset::Plan);
  Bounds bounds = engine.bounds(red);
  bounds.add(engine.bounds(blue));
  frame.camera.fit(bounds, 1.0f);
  frame.scene_bounds = bounds;
  auto draw = [&](std::vector<std::pair<MeshId, DrawStyle>> order) {
    engine.begin_frame(frame);
    for (const auto& [mesh, style] : order) engine.draw(mesh, style);
    engine.end_frame();
    return engine.read_pixels();
  };
  Pictures p;
  p.red_first = draw({{red, flat({1, 0, 0})}, {blue, flat({0, 0, 1})}});
  p.blue_first = draw({{blue, flat({0, 0, 1})}, {red, flat({1, 0, 0})}});
  p.background = draw({});
  REQUIRE(engine.take_errors().empty());
  return p;
}

}  // namespace

TEST_CASE("crossing transparent surfaces look the same in either submission order", "[egl][transparency]") {
  // One sample: the transparent pass tests against the picture's own
  // depth; four: against a copy of the multisampled depth.
  const int samples = GENERATE(1, 4);
  INFO(samples << " samples per pixel");
  const Pictures p = render_both_orders(samples);
  REQUIRE(p.red_first.rgba.size() == p.blue_first.rgba.size());
  write_png(p.red_first, ADIT_BINARY_DIR "/tests/transparency_red_first.png");
  write_png(p.blue_first, ADIT_BINARY_DIR "/tests/transparency_blue_first.png");
  // Tolerance: one 8-bit step. Blending sums two terms, and a + b == b + a
  // exactly in floating point, so only the final rounding may differ. A
  // per-mesh sort draws one quad over the other everywhere and differs by
  // about half the colour range across the whole overlap.
  int worst = 0;
  for (std::size_t i = 0; i < p.red_first.rgba.size(); ++i)
    worst = std::max(worst, std::abs(int(p.red_first.rgba[i]) - int(p.blue_first.rgba[i])));
  CHECK(worst <= 1);

  // Where they overlap, the nearer surface dominates, and the mix is close
  // to exact back-to-front compositing of two 50% layers over the
  // background: near 0.5, far 0.25, background 0.25. Weighted blended OIT
  // approximates that ordering with depth weights; 0.2 of full scale is
  // the stated tolerance per channel (about 50 of 255), tight enough that
  // a far-over-near order (near 0.25, far 0.5) fails on the red and blue
  // channels.
  const int x = 80;
  for (int y : {30, 130}) {  // upper half: red nearer; lower half: blue nearer
    const bool red_near = y < 80;
    const std::uint8_t* px = p.red_first.pixel(x, y);
    const std::uint8_t* bg = p.background.pixel(x, y);
    const double red = px[0] / 255.0, blue = px[2] / 255.0;
    const double near = 0.5, far = 0.25, behind = 0.25;
    const double expect_red = (red_near ? near : far) + behind * bg[0] / 255.0;
    const double expect_blue = (red_near ? far : near) + behind * bg[2] / 255.0;
    INFO("pixel (" << x << ", " << y << "): red " << red << ", blue " << blue);
    CHECK((red_near ? red > blue : blue > red));
    CHECK(red == Approx(expect_red).margin(0.2));
    CHECK(blue == Approx(expect_blue).margin(0.2));
  }
}
