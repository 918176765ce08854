#include "render/confidence_legend.h"

#include "render/confidence_colours.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace adit::render {
namespace {

constexpr float kMargin = 14, kPad = 10, kCell = 9, kTick = 5;

std::string title_of(const ColourBar& bar) {
  return bar.title + (bar.unit.empty() ? "" : " (" + bar.unit + ")");
}

std::string caption_of(const ColourBar& bar) {
  return bar.confidence.empty() ? "confidence" : bar.confidence;
}

}  // namespace

ConfidenceLegendLayout confidence_legend_layout(const ColourBar& bar, const Font& font, int width,
                                                int height, float right) {
  ConfidenceLegendLayout l;
  l.rows = std::max(bar.mapping.bands, 1);
  const float line = font.line_height();
  float label_width = 0;
  for (const std::string& s : tick_labels(bar.mapping.min, bar.mapping.max, l.rows))
    label_width = std::max(label_width, font.text_size(s).x);
  l.cell_width = kCell;
  const float grid_width = l.cell_width * l.columns;
  const float grid_height =
      std::clamp(float(height) * 0.5f, std::min(100.0f, float(height) * 0.7f), 26.0f * l.rows + 40);
  l.cell_height = grid_height / l.rows;
  const float content_width =
      std::max({grid_width + kTick + 4 + label_width, font.text_size(title_of(bar)).x,
                font.text_size(caption_of(bar)).x});
  const float panel_w = content_width + 2 * kPad;
  // Title, grid, "0 ... 1" under it, the caption.
  const float panel_h = line * 1.5f + grid_height + line * 2.2f + 2 * kPad;
  l.panel_min = {float(width) - right - kMargin - panel_w,
                 std::max(0.0f, 0.5f * (float(height) - panel_h))};
  l.panel_max = l.panel_min + glm::vec2(panel_w, panel_h);
  l.grid_min = l.panel_min + glm::vec2(kPad, kPad + line * 1.5f);
  return l;
}

float add_confidence_legend(Overlay& overlay, const ColourBar& bar, int width, int height,
                            float right) {
  const Font& font = overlay.font();
  const ConfidenceLegendLayout l = confidence_legend_layout(bar, font, width, height, right);
  const float line = font.line_height();
  const glm::vec4 text_colour(0.93f, 0.94f, 0.96f, 1.0f), edge(0.9f, 0.9f, 0.9f, 0.9f);
  overlay.rect(l.panel_min, l.panel_max, {0.06f, 0.07f, 0.09f, 0.62f});
  overlay.text(l.panel_min + glm::vec2(kPad, kPad), title_of(bar), text_colour);

  const float grid_height = l.cell_height * l.rows, grid_width = l.cell_width * l.columns;
  for (int row = 0; row < l.rows; ++row) {
    // Interval `row` from the bottom, as the plane numbers them from its minimum.
    const float y1 = l.grid_min.y + grid_height - row * l.cell_height;
    for (int column = 0; column < l.columns; ++column) {
      const double confidence = double(column) / (l.columns - 1);
      const glm::vec3 c = confidence_fill(row, confidence);
      const float x0 = l.grid_min.x + column * l.cell_width;
      overlay.rect({std::floor(x0), std::floor(y1 - l.cell_height)},
                   {std::ceil(x0 + l.cell_width), std::ceil(y1)}, glm::vec4(c, 1.0f));
    }
  }
  const std::vector<std::string> labels = tick_labels(bar.mapping.min, bar.mapping.max, l.rows);
  const float x_ticks = l.grid_min.x + grid_width;
  for (int i = 0; i <= l.rows; ++i) {
    const float y = std::round(l.grid_min.y + grid_height - i * l.cell_height);
    overlay.rect({x_ticks, y - 0.5f}, {x_ticks + kTick, y + 0.5f}, edge);
    overlay.text({x_ticks + kTick + 4, y - 0.5f * line}, labels[i], text_colour);
  }
  // Confidence along the bottom: 0 under the first column, 1 under the last.
  const float y_axis = l.grid_min.y + grid_height + 3;
  overlay.text({l.grid_min.x + 0.5f * l.cell_width, y_axis}, "0", text_colour, Align::Centre);
  overlay.text({l.grid_min.x + grid_width - 0.5f * l.cell_width, y_axis}, "1", text_colour,
               Align::Centre);
  overlay.text({l.grid_min.x, y_axis + line * 1.1f}, caption_of(bar), text_colour);
  return right + kMargin + (l.panel_max.x - l.panel_min.x);
}

}  // namespace adit::render
