// The hsv_confidence legend drawn by the OpenGL engine (EGL): each cell's
// pixel is the colour the plane gets for that contour interval and
// confidence (confidence_fill), checked also against known HSV values.
#include "render/confidence_legend.h"
#include "render/confidence_colours.h"
#include "render/font.h"
#include "render/gl_engine.h"
#include "render/offscreen_context.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;

namespace {

std::array<int, 3> pixel(const Image& image, glm::vec2 at) {
  const std::uint8_t* p = image.pixel(int(at.x), int(at.y));
  return {p[0], p[1], p[2]};
}

bool near(const std::array<int, 3>& got, glm::vec3 want) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(got[k] - int(std::lround(want[k] * 255.0f))) > 1) return false;
  return true;
}

}  // namespace

TEST_CASE("the confidence legend shows each interval's hue at each confidence", "[egl]") {
  const ColourBar legend{
      {ColourMapId::Viridis, 4900.0f, 5800.0f, 9}, "velocity", "m/s", true, "confidence"};
  const int width = 640, height = 400;
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  FrameSettings frame;
  frame.width = width;
  frame.height = height;
  engine.begin_frame(frame);
  engine.draw_colour_bar(legend);
  engine.end_frame();
  const Image image = engine.read_pixels();
  CHECK(engine.take_errors().empty());
  write_png(image, ADIT_BINARY_DIR "/tests/confidence_legend.png");

  const Font font(15.0f);  // the engine's overlay font
  const ConfidenceLegendLayout l = confidence_legend_layout(legend, font, width, height, 0);
  REQUIRE(l.rows == 9);
  REQUIRE(l.columns == kConfidenceSteps + 1);
  CHECK(l.panel_max.x <= width);
  auto cell = [&](int row, int column) {  // row 0: the lowest interval, at the bottom
    return l.grid_min +
           glm::vec2((column + 0.5f) * l.cell_width, (l.rows - row - 0.5f) * l.cell_height);
  };
  for (int row = 0; row < l.rows; ++row)
    for (int column = 0; column < l.columns; ++column) {
      INFO("interval " << row << ", confidence " << column << "/10");
      CHECK(near(pixel(image, cell(row, column)), confidence_fill(row, column / 10.0)));
    }
  // Known values: 4900-5000 is red, 5100-5200 green, 5300-5400 blue,
  // 5500-5600 red again (six hues); confidence 0 is white.
  CHECK(near(pixel(image, cell(0, 10)), {1, 0, 0}));
  CHECK(near(pixel(image, cell(2, 10)), {0, 1, 0}));
  CHECK(near(pixel(image, cell(4, 5)), {0.5f, 0.5f, 1}));
  CHECK(near(pixel(image, cell(6, 10)), {1, 0, 0}));
  CHECK(near(pixel(image, cell(7, 0)), {1, 1, 1}));
  // Left of the panel: the background, not a cell.
  CHECK_FALSE(near(pixel(image, l.panel_min - glm::vec2(4, -40)), confidence_fill(0, 1.0)));
}
