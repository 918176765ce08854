// The legend of an hsv_confidence layer (confidence_layers.h), where the
// colour bars go: a grid of cells, one row per contour interval from the
// minimum at the bottom (its hue, its value range at the ticks on the
// right) and one column per confidence step from 0 at the left to 1 at the
// right (the saturation), each cell the colour confidence_fill gives the
// plane there.
#pragma once

#include "render/overlay.h"
#include "render/render_engine.h"

#include <glm/vec2.hpp>

namespace adit::render {

struct ConfidenceLegendLayout {
  glm::vec2 panel_min, panel_max;  // pixels, y down
  glm::vec2 grid_min;              // top left of the top row's first cell
  float cell_width = 0, cell_height = 0;
  int rows = 1;                  // contour intervals
  int columns = kLegendColumns;  // confidence 0, 0.1, ... 1
  static constexpr int kLegendColumns = 11;
};

// Where the legend of `bar` goes in a width x height picture, left of
// `right` pixels already taken at the right edge.
ConfidenceLegendLayout confidence_legend_layout(const ColourBar& bar, const Font& font, int width,
                                                int height, float right);

// Draws it; returns the pixels taken at the right edge so far (as
// add_colour_bar does).
float add_confidence_legend(Overlay& overlay, const ColourBar& bar, int width, int height,
                            float right);

}  // namespace adit::render
