#include "render/strength_colours.h"

#include <algorithm>
#include <cmath>

namespace adit::render {

bool is_strength_factor(const std::string& field) {
  static const std::string name = "strength_factor";
  return field == name ||
         (field.size() > name.size() &&
          field.compare(field.size() - name.size() - 1, std::string::npos, "." + name) == 0);
}

int strength_factor_intervals(int requested) {
  if (requested >= 10) return 10;
  if (requested >= 5 || requested <= 0) return 8;
  return 4;
}

ScalarMapping strength_factor_mapping(int intervals) {
  return {ColourMapId::Strength, 0.0f, 2.0f, strength_factor_intervals(intervals)};
}

glm::vec3 mapped_colour(const ScalarMapping& mapping, float value) {
  // gl_shaders.cpp, kMeshFragment: clamp to the range, then the band centre.
  float t = std::clamp((value - mapping.min) / (mapping.max - mapping.min), 0.0f, 1.0f);
  if (mapping.bands > 0) {
    const float bands = float(mapping.bands);
    t = (std::min(std::floor(t * bands), bands - 1.0f) + 0.5f) / bands;
  }
  return colour_map(mapping.map).at(t);
}

}  // namespace adit::render
