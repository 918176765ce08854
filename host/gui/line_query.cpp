#include "gui/line_query.h"

#include "render/font.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adit::gui {

std::vector<double> round_ticks(double lo, double hi, int target) {
  const double rough = (hi - lo) / std::max(target, 1);
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= rough) {
      step = m * power;
      break;
    }
  std::vector<double> ticks;  // multiples of step, not sums, so no drift
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k)
    ticks.push_back(k == 0 ? 0.0 : k * step);
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = std::clamp(int(-std::floor(std::log10(step) + 1e-9)), 0, 9);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::optional<GraphData> graph_data(const core::PointQuery& query, const std::string& field) {
  GraphData data;
  bool any = false;
  for (std::size_t i = 0; i < query.points.size(); ++i) {
    const double v = core::query_value(query, i, field);
    data.distance.push_back(core::query_distance(query, i));
    data.value.push_back(v);
    if (std::isnan(v)) continue;
    data.y_lo = any ? std::min(data.y_lo, v) : v;
    data.y_hi = any ? std::max(data.y_hi, v) : v;
    any = true;
  }
  if (!any) return std::nullopt;
  data.x_lo = 0;
  data.x_hi = std::max(data.distance.back(), 1e-12);
  // A constant field still gets a visible range.
  if (data.y_hi - data.y_lo < 1e-9 * std::max(1.0, std::abs(data.y_hi))) {
    data.y_lo -= 1;
    data.y_hi += 1;
  }
  const std::vector<double> ticks = round_ticks(data.y_lo, data.y_hi);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  data.y_lo = std::floor(data.y_lo / step) * step;  // the axis ends on ticks
  data.y_hi = std::ceil(data.y_hi / step) * step;
  return data;
}

std::string field_label(const std::string& field) {
  const std::string unit = core::query_field_unit(field);
  return unit.empty() ? field : field + " (" + unit + ")";
}

namespace {

// Pixel drawing into an RGBA image, clipped at its edges.
class Canvas {
 public:
  Canvas(render::Image& image) : image_(image) {}

  void blend(int x, int y, const float rgb[3], float alpha) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || alpha <= 0) return;
    std::uint8_t* p = &image_.rgba[(std::size_t(y) * image_.width + x) * 4];
    for (int c = 0; c < 3; ++c)
      p[c] = std::uint8_t(std::lround(p[c] * (1 - alpha) + 255 * rgb[c] * alpha));
  }
  void rect(int x0, int y0, int x1, int y1, const float rgb[3]) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) blend(x, y, rgb, 1);
  }
  // A line `width` pixels wide, as overlapping squares along it.
  void line(double x0, double y0, double x1, double y1, const float rgb[3], int width = 1) {
    const int steps = int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      const int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
      rect(x - (width - 1) / 2, y - (width - 1) / 2, x + width / 2, y + width / 2, rgb);
    }
  }
  // Text with its top-left corner at (x, y): the font atlas' coverage,
  // sampled at each pixel's centre.
  void text(const render::Font& font, const std::string& text, double x, double y,
            const float rgb[3]) {
    const std::vector<std::uint8_t>& atlas = font.atlas_pixels();
    const int aw = font.atlas_width(), ah = font.atlas_height();
    for (unsigned char c : text) {
      render::GlyphQuad q;
      if (!font.glyph(c, q)) continue;
      for (int py = int(std::floor(y + q.p0.y)); py < int(std::ceil(y + q.p1.y)); ++py)
        for (int px = int(std::floor(x + q.p0.x)); px < int(std::ceil(x + q.p1.x)); ++px) {
          const double s = (px + 0.5 - x - q.p0.x) / std::max(1e-6f, q.p1.x - q.p0.x);
          const double t = (py + 0.5 - y - q.p0.y) / std::max(1e-6f, q.p1.y - q.p0.y);
          if (s < 0 || s >= 1 || t < 0 || t >= 1) continue;
          const int u = std::clamp(int((q.uv0.x + s * (q.uv1.x - q.uv0.x)) * aw), 0, aw - 1);
          const int v = std::clamp(int((q.uv0.y + t * (q.uv1.y - q.uv0.y)) * ah), 0, ah - 1);
          blend(px, py, rgb, atlas[(std::size_t(v) * aw + u) * 4 + 3] / 255.0f);
        }
      x += q.advance;
    }
  }

 private:
  render::Image& image_;
};

}  // namespace

render::Image line_graph_image(const core::PointQuery& query, const std::string& field, int width,
                               int height) {
  const std::optional<GraphData> data = graph_data(query, field);
  if (!data) throw Error("the line has no " + field + " values (every point is inside an opening)");
  render::Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(std::size_t(width) * height * 4, 255);
  Canvas canvas(image);
  const render::Font font(15.0f);
  const float black[3] = {0, 0, 0}, grey[3] = {0.85f, 0.85f, 0.85f}, blue[3] = {0.1f, 0.3f, 0.8f};
  const double left = 80, right = width - 20.0, top = 40, bottom = height - 50.0;
  auto sx = [&](double d) {
    return left + (d - data->x_lo) / (data->x_hi - data->x_lo) * (right - left);
  };
  auto sy = [&](double v) {
    return bottom - (v - data->y_lo) / (data->y_hi - data->y_lo) * (bottom - top);
  };

  const std::vector<double> xt = round_ticks(data->x_lo, data->x_hi),
                            yt = round_ticks(data->y_lo, data->y_hi);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    canvas.line(sx(t), top, sx(t), bottom, grey);
    canvas.line(sx(t), bottom, sx(t), bottom + 6, black);
    const std::string label = tick_label(t, xstep);
    canvas.text(font, label, sx(t) - font.text_size(label).x / 2, bottom + 8, black);
  }
  for (double t : yt) {
    canvas.line(left, sy(t), right, sy(t), grey);
    canvas.line(left - 6, sy(t), left, sy(t), black);
    const std::string label = tick_label(t, ystep);
    canvas.text(font, label, left - 9 - font.text_size(label).x, sy(t) - font.line_height() / 2,
                black);
  }
  canvas.line(left, top, left, bottom, black, 2);
  canvas.line(left, bottom, right, bottom, black, 2);
  const std::string x_title = "distance along the line (m)";
  canvas.text(font, x_title, (left + right - font.text_size(x_title).x) / 2, bottom + 28, black);
  canvas.text(font, field_label(field), left, top - font.line_height() - 8, black);

  for (std::size_t i = 1; i < data->value.size(); ++i) {
    const double a = data->value[i - 1], b = data->value[i];
    if (std::isnan(a) || std::isnan(b)) continue;  // broken inside an opening
    canvas.line(sx(data->distance[i - 1]), sy(a), sx(data->distance[i]), sy(b), blue, 2);
  }
  return image;
}

}  // namespace adit::gui
