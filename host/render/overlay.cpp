#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adit::render {

void Overlay::quad(glm::vec2 p0, glm::vec2 p1, glm::vec2 uv0, glm::vec2 uv1, glm::vec4 colour) {
  const OverlayVertex a{p0, uv0, colour}, b{{p1.x, p0.y}, {uv1.x, uv0.y}, colour},
      c{p1, uv1, colour}, d{{p0.x, p1.y}, {uv0.x, uv1.y}, colour};
  vertices_.insert(vertices_.end(), {a, b, c, a, c, d});
}

void Overlay::rect(glm::vec2 top_left, glm::vec2 bottom_right, glm::vec4 colour) {
  const glm::vec2 white = font_.white_uv();
  quad(top_left, bottom_right, white, white, colour);
}

void Overlay::text(glm::vec2 anchor, const std::string& text, glm::vec4 colour, Align align) {
  const float width = font_.text_size(text).x;
  glm::vec2 pen = anchor;
  if (align == Align::Centre) pen.x -= 0.5f * width;
  if (align == Align::Right) pen.x -= width;
  pen = glm::round(pen);  // crisp glyphs on whole pixels
  for (unsigned char c : text) {
    GlyphQuad g;
    if (!font_.glyph(c, g)) continue;
    quad(pen + g.p0, pen + g.p1, g.uv0, g.uv1, colour);
    pen.x += g.advance;
  }
}

void Overlay::outlined_text(glm::vec2 anchor, const std::string& text, glm::vec4 colour,
                            Align align) {
  const glm::vec4 halo(0.0f, 0.0f, 0.0f, 0.55f * colour.a);
  for (glm::vec2 d : {glm::vec2(-1, 0), glm::vec2(1, 0), glm::vec2(0, -1), glm::vec2(0, 1)})
    this->text(anchor + d, text, halo, align);
  this->text(anchor, text, colour, align);
}

std::vector<std::string> tick_labels(float min, float max, int intervals) {
  intervals = std::max(intervals, 1);
  const double step = (double(max) - double(min)) / intervals;
  // The fewest decimals that show the first tick and the step exactly
  // (0.5 steps: one decimal); otherwise enough to resolve one step.
  int decimals = -1;
  for (int d = 0; d <= 4 && decimals < 0; ++d) {
    const double scale = std::pow(10.0, d);
    auto whole = [&](double v) { return std::fabs(v * scale - std::round(v * scale)) < 1e-3; };
    if (whole(step) && whole(double(min))) decimals = d;
  }
  if (decimals < 0 && step > 0 && std::isfinite(step))
    decimals = std::clamp(int(std::ceil(-std::log10(step))) + 1, 0, 6);
  decimals = std::max(decimals, 0);
  const double magnitude = std::max(std::fabs(double(min)), std::fabs(double(max)));
  const bool scientific = magnitude >= 1e6 || (magnitude > 0 && magnitude < 1e-3);
  std::vector<std::string> labels;
  for (int i = 0; i <= intervals; ++i) {
    double value = double(min) + step * i;
    if (std::fabs(value) < step * 1e-6) value = 0.0;  // no "-0.00"
    char buffer[64];
    if (scientific)
      std::snprintf(buffer, sizeof buffer, "%.3g", value);
    else
      std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    labels.push_back(buffer);
  }
  return labels;
}

float add_colour_bar(Overlay& overlay, const ColourBar& bar, int width, int height, float right) {
  const ColourMap& map = colour_map(bar.mapping.map);
  const int bands = bar.mapping.bands > 0 ? bar.mapping.bands : 8;
  // Smooth mappings are drawn as many thin bands, labelled at 8 steps.
  const int strips = bar.mapping.bands > 0 ? bands : 64;
  const std::vector<std::string> labels = tick_labels(bar.mapping.min, bar.mapping.max, bands);

  const Font& font = overlay.font();
  const float line = font.line_height();
  float label_width = 0;
  for (const std::string& s : labels) label_width = std::max(label_width, font.text_size(s).x);
  std::string title = bar.title;
  if (!bar.unit.empty()) title += (title.empty() ? "" : " ") + ("(" + bar.unit + ")");
  const float title_width = font.text_size(title).x;

  const float margin = 14, pad = 10, bar_width = 22, tick = 5;
  const float bar_height =
      std::clamp(float(height) * 0.55f, std::min(120.0f, float(height) * 0.8f), 30.0f * bands + 60);
  const float content_width = std::max(bar_width + tick + 4 + label_width, title_width);
  const float panel_w = content_width + 2 * pad;
  const float panel_h = bar_height + line * 1.5f + 2 * pad + line * 0.5f;
  const glm::vec2 panel0(float(width) - right - margin - panel_w, 0.5f * (float(height) - panel_h));
  overlay.rect(panel0, panel0 + glm::vec2(panel_w, panel_h), {0.06f, 0.07f, 0.09f, 0.62f});

  const glm::vec4 text_colour(0.93f, 0.94f, 0.96f, 1.0f);
  overlay.text(panel0 + glm::vec2(pad, pad), title, text_colour);

  const glm::vec2 bar0 = panel0 + glm::vec2(pad, pad + line * 1.5f + line * 0.25f);
  const float strip_h = bar_height / strips;
  for (int i = 0; i < strips; ++i) {
    // Band i runs from the bottom (minimum) up; its colour is the map at the
    // band's centre, exactly what the shader uses for discrete bands.
    const glm::vec3 c = map.at((i + 0.5f) / strips);
    const float y1 = bar0.y + bar_height - i * strip_h;
    overlay.rect({bar0.x, std::floor(y1 - strip_h)}, {bar0.x + bar_width, std::ceil(y1)},
                 glm::vec4(c, 1.0f));
  }
  const glm::vec4 edge(0.9f, 0.9f, 0.9f, 0.9f);
  for (int i = 0; i <= bands; ++i) {
    const float y = std::round(bar0.y + bar_height - i * bar_height / bands);
    overlay.rect({bar0.x + bar_width, y - 0.5f}, {bar0.x + bar_width + tick, y + 0.5f}, edge);
    overlay.text({bar0.x + bar_width + tick + 4, y - 0.5f * line}, labels[i], text_colour);
  }
  // A thin frame around the bar.
  overlay.rect(bar0 - glm::vec2(1, 1), {bar0.x + bar_width + 1, bar0.y}, edge);
  overlay.rect({bar0.x - 1, bar0.y + bar_height}, {bar0.x + bar_width + 1, bar0.y + bar_height + 1},
               edge);
  overlay.rect({bar0.x - 1, bar0.y}, {bar0.x, bar0.y + bar_height}, edge);
  overlay.rect({bar0.x + bar_width, bar0.y}, {bar0.x + bar_width + 1, bar0.y + bar_height}, edge);
  return right + margin + panel_w;
}

void add_title(Overlay& overlay, const std::string& title, int width) {
  if (title.empty()) return;
  const float pad = 8, margin = 10, line = overlay.font().line_height();
  const float text_width =
      std::min(overlay.font().text_size(title).x, float(width) - 2 * (margin + pad));
  overlay.rect({margin, margin}, {margin + text_width + 2 * pad, margin + line + 2 * pad},
               {0.06f, 0.07f, 0.09f, 0.62f});
  overlay.text({margin + pad, margin + pad}, title, {0.96f, 0.96f, 0.98f, 1.0f});
}

double scale_bar_length(double units_per_pixel, int width) {
  const double wanted = 0.2 * width * units_per_pixel;
  if (!(wanted > 0) || !std::isfinite(wanted)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  double best = decade;
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(std::log(step * decade / wanted)) < std::abs(std::log(best / wanted)))
      best = step * decade;
  return best;
}

void add_scale_bar(Overlay& overlay, double units_per_pixel, int width, int height) {
  const double length = scale_bar_length(units_per_pixel, width);
  if (length <= 0) return;
  const float pixels = float(length / units_per_pixel), thick = 6,
              line = overlay.font().line_height();
  // Right of the axis triad (bottom left, up to 150 px square).
  const float x0 = float(std::clamp(std::min(width, height) / 4, 90, 150)) + 30,
              y1 = float(height) - 18;
  const float y0 = y1 - thick;
  const glm::vec4 dark(0.05f, 0.05f, 0.06f, 1.0f), light(0.95f, 0.95f, 0.95f, 1.0f);
  overlay.rect({x0 - 1, y0 - 1}, {x0 + pixels + 1, y1 + 1}, dark);
  for (int q = 0; q < 4; ++q)
    overlay.rect({x0 + q * pixels / 4, y0}, {x0 + (q + 1) * pixels / 4, y1}, q % 2 ? dark : light);
  char text[32];
  std::snprintf(text, sizeof text, length >= 1 ? "%.0f m" : "%.3g m", length);
  overlay.outlined_text({x0 + pixels / 2, y0 - line - 3}, text, light, Align::Centre);
}

}  // namespace adit::render
