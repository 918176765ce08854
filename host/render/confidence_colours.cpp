#include "render/confidence_colours.h"

#include <algorithm>
#include <cmath>

namespace adit::render {

glm::vec3 hsv_to_rgb(float hue_degrees, float saturation, float value) {
  float h = std::fmod(hue_degrees, 360.0f);
  if (h < 0) h += 360.0f;
  const float c = value * saturation;
  const float x = c * (1.0f - std::abs(std::fmod(h / 60.0f, 2.0f) - 1.0f));
  const float m = value - c;
  glm::vec3 rgb;
  if (h < 60)
    rgb = {c, x, 0};
  else if (h < 120)
    rgb = {x, c, 0};
  else if (h < 180)
    rgb = {0, c, x};
  else if (h < 240)
    rgb = {0, x, c};
  else if (h < 300)
    rgb = {x, 0, c};
  else
    rgb = {c, 0, x};
  return rgb + glm::vec3(m);
}

int contour_interval(double value, double first_level, double interval) {
  return static_cast<int>(std::floor((value - first_level) / interval));
}

float interval_hue(int interval) {
  const int hue = ((interval % 6) + 6) % 6;
  return 60.0f * static_cast<float>(hue);
}

namespace {
float clamped(double confidence) {
  return std::isnan(confidence) ? 0.0f : static_cast<float>(std::clamp(confidence, 0.0, 1.0));
}
}  // namespace

glm::vec3 confidence_fill(int interval, double confidence) {
  return hsv_to_rgb(interval_hue(interval), clamped(confidence), 1.0f);
}

glm::vec3 confidence_line(double confidence) {
  // Value falls from white (1) to 0.1 as confidence rises; no hue.
  return hsv_to_rgb(0.0f, 0.0f, 1.0f - 0.9f * clamped(confidence));
}

double mean_corner_confidence(const Grid3D& grid, const Field& confidence, Vec3 point) {
  const double p[3] = {point.x, point.y, point.z};
  const double origin[3] = {grid.origin.x, grid.origin.y, grid.origin.z};
  const double spacing[3] = {grid.spacing.x, grid.spacing.y, grid.spacing.z};
  int low[3], high[3];
  for (int a = 0; a < 3; ++a) {
    if (grid.dims[a] <= 1) {
      // A flat axis: the one layer of points, at any distance along it.
      low[a] = high[a] = 0;
      continue;
    }
    const double t = (p[a] - origin[a]) / spacing[a];
    const double last = grid.dims[a] - 1;
    if (!(t >= -1e-9 && t <= last + 1e-9)) return std::nan("");
    low[a] = std::min(static_cast<int>(std::floor(std::max(t, 0.0))), grid.dims[a] - 2);
    high[a] = low[a] + 1;
  }
  double sum = 0;
  int count = 0;
  for (int k = low[2]; k <= high[2]; ++k)
    for (int j = low[1]; j <= high[1]; ++j)
      for (int i = low[0]; i <= high[0]; ++i) {
        const double c = confidence.values[grid.index(i, j, k)];
        if (std::isnan(c)) continue;
        sum += c;
        ++count;
      }
  return count ? sum / count : std::nan("");
}

}  // namespace adit::render
