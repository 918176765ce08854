#include "render/draw_order.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace adit::render {

std::vector<std::size_t> draw_order(const std::vector<DrawItem>& items, const Camera& camera) {
  std::vector<std::size_t> opaque, transparent;
  for (std::size_t i = 0; i < items.size(); ++i)
    (items[i].opacity < 1.0f ? transparent : opaque).push_back(i);
  const glm::vec3 eye = camera.eye(), forward = camera.forward();
  auto depth = [&](std::size_t i) { return glm::dot(items[i].bounds.centre() - eye, forward); };
  std::stable_sort(transparent.begin(), transparent.end(),
                   [&](std::size_t a, std::size_t b) { return depth(a) > depth(b); });
  opaque.insert(opaque.end(), transparent.begin(), transparent.end());
  return opaque;
}

}  // namespace adit::render
