// Colour maps: scalar in [0, 1] -> sRGB colour. The sequential maps
// (viridis, plasma, inferno) are perceptually uniform, with
// lightness rising monotonically; coolwarm is Moreland's diverging map; jet
// is the traditional rainbow kept for people who compare with older programs;
// strength is the strength-factor map: warm (red to pale orange) below the
// middle, cool (pale to deep blue) from it, with a step between, so SF < 1
// reads as warm wherever SF = 1 sits at the middle (strength_colours.h).
// Each map is a short list of published control points joined linearly.
#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace adit::render {

enum class ColourMapId { Viridis, Plasma, Inferno, CoolWarm, Jet, Strength };

struct ColourMap {
  ColourMapId id;
  const char* name;          // "viridis", as on the command line and in files
  bool perceptually_uniform;  // lightness monotone and even
  std::vector<glm::vec3> control_points;  // sRGB in [0, 1], evenly spaced in t
  // Two halves: the first half of the points spans t in [0, 0.5), the
  // second [0.5, 1], not joined across the middle.
  bool split_at_middle;

  // t is clamped to [0, 1].
  glm::vec3 at(float t) const;
  // `count` colours sampled evenly from t = 0 to t = 1 (count >= 2).
  std::vector<glm::vec3> sample(int count) const;
};

const ColourMap& colour_map(ColourMapId id);
const std::vector<ColourMapId>& all_colour_maps();
std::optional<ColourMapId> parse_colour_map(const std::string& name);  // case-insensitive

// CIE L* (0 black .. 100 white) of an sRGB colour, D65 white.
float cie_lightness(glm::vec3 srgb);

}  // namespace adit::render
