// 2D drawing in pixel coordinates over the 3D picture: filled rectangles and
// text, gathered as textured triangles a backend draws in one call. The
// colour bar and the axis-triad labels are laid out here, without GL.
#pragma once

#include "render/font.h"
#include "render/render_engine.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace adit::render {

struct OverlayVertex {
  glm::vec2 position;  // pixels, origin at the top left, y down
  glm::vec2 uv;
  glm::vec4 colour;
};

enum class Align { Left, Centre, Right };

class Overlay {
 public:
  explicit Overlay(const Font& font) : font_(font) {}

  void rect(glm::vec2 top_left, glm::vec2 bottom_right, glm::vec4 colour);
  // `top_left` is the top of the text line; the x anchor follows `align`.
  void text(glm::vec2 anchor, const std::string& text, glm::vec4 colour, Align align = Align::Left);
  // Text with a dark halo, readable on any background.
  void outlined_text(glm::vec2 anchor, const std::string& text, glm::vec4 colour,
                     Align align = Align::Left);
  const Font& font() const { return font_; }

  const std::vector<OverlayVertex>& vertices() const { return vertices_; }
  void clear() { vertices_.clear(); }

 private:
  void quad(glm::vec2 p0, glm::vec2 p1, glm::vec2 uv0, glm::vec2 uv1, glm::vec4 colour);

  const Font& font_;
  std::vector<OverlayVertex> vertices_;
};

// Tick labels for a range split in `intervals`: as few decimals as still
// tell neighbouring ticks apart ("-12.5", "0", "12.5").
std::vector<std::string> tick_labels(float min, float max, int intervals);

// Lays out the colour bar against the right edge of a width x height
// picture, `right` pixels further left (bars of several fields side by
// side); returns how far left of `right` it reaches, gap included.
float add_colour_bar(Overlay& overlay, const ColourBar& bar, int width, int height,
                     float right = 0);

// A title across the top left of the picture, on a dark panel.
void add_title(Overlay& overlay, const std::string& title, int width);

// The scale bar's length: the round length (1, 2 or 5 times a power of ten,
// in scene units) closest to a fifth of the picture's width.
double scale_bar_length(double units_per_pixel, int width);
// A scale bar (alternating black and white quarters) with its length in
// metres, at the bottom of the picture right of the axis triad. Only
// meaningful where a length reads the same at every depth: orthographic views.
void add_scale_bar(Overlay& overlay, double units_per_pixel, int width, int height);

}  // namespace adit::render
