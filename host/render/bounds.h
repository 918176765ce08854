// An axis-aligned bounding box in scene coordinates (model coordinates minus
// the scene origin, so floats keep their precision at mine coordinates).
#pragma once

#include <glm/vec3.hpp>

#include <limits>

namespace adit::render {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  bool empty() const { return min.x > max.x; }
  void add(glm::vec3 p);
  void add(const Bounds& other);
  glm::vec3 centre() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return empty() ? glm::vec3(0.0f) : max - min; }
  float radius() const;  // half the diagonal
};

}  // namespace adit::render
