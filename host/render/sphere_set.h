// Spheres the engine draws as camera-facing impostors (seismic events):
// each a centre, a radius and a scalar; no triangles, so 100,000 of them
// cost one point each on the screen, and each is shaded as an exact sphere
// (ray against sphere per pixel, with its depth) so it meets walls and other
// spheres where the geometry says.
#pragma once

#include "render/bounds.h"

#include <adit/geometry.h>

#include <functional>
#include <string>
#include <vector>

namespace adit::render {

struct SphereSet {
  std::vector<Vec3> centres;   // model coordinates
  std::vector<float> radii;    // model units, > 0
  std::vector<float> scalars;  // coloured by the draw style's mapping; empty: the style's colour
};

// Empty when the set is well formed; otherwise what is wrong (sizes that
// differ, a radius that is not positive, a centre that is not finite).
std::string check_spheres(const SphereSet& spheres);

// Bounds of the spheres after `to_scene`, radii included.
Bounds sphere_bounds(const SphereSet& spheres, const std::function<glm::vec3(Vec3)>& to_scene);

}  // namespace adit::render
