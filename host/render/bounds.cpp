#include "render/bounds.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace adit::render {

void Bounds::add(glm::vec3 p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Bounds::add(const Bounds& other) {
  if (other.empty()) return;
  add(other.min);
  add(other.max);
}

float Bounds::radius() const { return empty() ? 0.0f : 0.5f * glm::length(max - min); }

}  // namespace adit::render
