#include "render/colour_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace adit::render {
namespace {

glm::vec3 rgb8(int r, int g, int b) { return glm::vec3(r, g, b) / 255.0f; }

// Control points: matplotlib's viridis / plasma / inferno sampled at evenly
// spaced t (the values published with the maps, van der Walt and Smith 2015), Moreland's "Diverging Color
// Maps for Scientific Visualization" (2009) table for coolwarm, ColorBrewer's
// RdYlBu in 10 classes (Brewer, colorbrewer2.org) for strength.
std::vector<ColourMap> build_maps() {
  std::vector<ColourMap> maps;
  maps.push_back({ColourMapId::Viridis, "viridis", true,
                  {rgb8(68, 1, 84), rgb8(72, 40, 120), rgb8(62, 73, 137), rgb8(49, 104, 142),
                   rgb8(38, 130, 142), rgb8(31, 158, 137), rgb8(53, 183, 121),
                   rgb8(110, 206, 88), rgb8(253, 231, 37)},
                  false});
  maps.push_back({ColourMapId::Plasma, "plasma", true,
                  {rgb8(13, 8, 135), rgb8(71, 3, 159), rgb8(115, 1, 168), rgb8(156, 23, 158),
                   rgb8(189, 55, 134), rgb8(216, 87, 107), rgb8(237, 121, 83),
                   rgb8(250, 158, 59), rgb8(253, 201, 38), rgb8(240, 249, 33)},
                  false});
  maps.push_back({ColourMapId::Inferno, "inferno", true,
                  {rgb8(0, 0, 4), rgb8(27, 12, 66), rgb8(75, 12, 107), rgb8(120, 28, 109),
                   rgb8(165, 44, 96), rgb8(207, 68, 70), rgb8(237, 105, 37), rgb8(251, 154, 6),
                   rgb8(247, 208, 60), rgb8(252, 255, 164)},
                  false});
  maps.push_back({ColourMapId::CoolWarm, "coolwarm", false,
                  {rgb8(59, 76, 192), rgb8(98, 130, 234), rgb8(141, 176, 254),
                   rgb8(184, 208, 249), rgb8(221, 221, 221), rgb8(245, 196, 173),
                   rgb8(244, 154, 123), rgb8(222, 96, 77), rgb8(180, 4, 38)},
                  false});
  // A jet-like rainbow: dark blue, blue, cyan, yellow, red, dark red.
  maps.push_back({ColourMapId::Jet, "jet", false,
                  {rgb8(0, 0, 128), rgb8(0, 0, 255), rgb8(0, 128, 255), rgb8(0, 255, 255),
                   rgb8(128, 255, 128), rgb8(255, 255, 0), rgb8(255, 128, 0), rgb8(255, 0, 0),
                   rgb8(128, 0, 0)},
                  false});
  // Strength factor: dark red, red, orange, light orange, pale yellow; then
  // pale blue, light blue, blue, mid blue, deep blue.
  maps.push_back({ColourMapId::Strength, "strength", false,
                  {rgb8(165, 0, 38), rgb8(215, 48, 39), rgb8(244, 109, 67), rgb8(253, 174, 97),
                   rgb8(254, 224, 144), rgb8(224, 243, 248), rgb8(171, 217, 233), rgb8(116, 173, 209),
                   rgb8(69, 117, 180), rgb8(49, 54, 149)},
                  true});
  return maps;
}

const std::vector<ColourMap>& maps() {
  static const std::vector<ColourMap> all = build_maps();
  return all;
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

glm::vec3 ColourMap::at(float t) const {
  t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f);
  auto join = [](const glm::vec3* points, std::size_t count, float u) {
    const float position = u * static_cast<float>(count - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(position), count - 2);
    const float f = position - static_cast<float>(i);
    return points[i] * (1.0f - f) + points[i + 1] * f;
  };
  if (!split_at_middle) return join(control_points.data(), control_points.size(), t);
  const std::size_t half = control_points.size() / 2;
  if (t < 0.5f) return join(control_points.data(), half, 2.0f * t);
  return join(control_points.data() + half, control_points.size() - half, 2.0f * t - 1.0f);
}

std::vector<glm::vec3> ColourMap::sample(int count) const {
  std::vector<glm::vec3> colours;
  count = std::max(count, 2);
  for (int i = 0; i < count; ++i) colours.push_back(at(static_cast<float>(i) / (count - 1)));
  return colours;
}

const ColourMap& colour_map(ColourMapId id) {
  for (const ColourMap& map : maps())
    if (map.id == id) return map;
  return maps().front();
}

const std::vector<ColourMapId>& all_colour_maps() {
  static const std::vector<ColourMapId> ids = [] {
    std::vector<ColourMapId> v;
    for (const ColourMap& map : maps()) v.push_back(map.id);
    return v;
  }();
  return ids;
}

std::optional<ColourMapId> parse_colour_map(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ColourMap& map : maps())
    if (lower == map.name) return map.id;
  return std::nullopt;
}

float cie_lightness(glm::vec3 srgb) {
  // Relative luminance Y from linear sRGB (ITU-R BT.709 primaries), then L*.
  const float y = 0.2126f * srgb_to_linear(srgb.r) + 0.7152f * srgb_to_linear(srgb.g) +
                  0.0722f * srgb_to_linear(srgb.b);
  const float f = y > 216.0f / 24389.0f ? std::cbrt(y) : (24389.0f / 27.0f * y + 16.0f) / 116.0f;
  return 116.0f * f - 16.0f;
}

}  // namespace adit::render
