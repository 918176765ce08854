#include "render/sphere_set.h"

#include <cmath>

namespace adit::render {

std::string check_spheres(const SphereSet& spheres) {
  const std::size_t n = spheres.centres.size();
  if (spheres.radii.size() != n)
    return "sphere set: " + std::to_string(spheres.radii.size()) + " radii for " +
           std::to_string(n) + " centres";
  if (!spheres.scalars.empty() && spheres.scalars.size() != n)
    return "sphere set: " + std::to_string(spheres.scalars.size()) + " scalars for " +
           std::to_string(n) + " centres";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = spheres.centres[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
      return "sphere set: centre " + std::to_string(i) + " is not finite";
    if (!(spheres.radii[i] > 0.0f) || !std::isfinite(spheres.radii[i]))
      return "sphere set: radius " + std::to_string(i) + " is " + std::to_string(spheres.radii[i]) +
             " (must be positive)";
  }
  return "";
}

Bounds sphere_bounds(const SphereSet& spheres, const std::function<glm::vec3(Vec3)>& to_scene) {
  Bounds b;
  for (std::size_t i = 0; i < spheres.centres.size() && i < spheres.radii.size(); ++i) {
    const glm::vec3 c = to_scene(spheres.centres[i]);
    const glm::vec3 r(spheres.radii[i]);
    b.add(c - r);
    b.add(c + r);
  }
  return b;
}

}  // namespace adit::render
