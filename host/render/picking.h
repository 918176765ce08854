// Picking: which point of the scene is under the mouse, and what the
// results say there. The ray is cast on the CPU against the scene's
// triangle layers (the same positions the engine draws), so it works with
// any backend and in tests.
#pragma once

#include "core/document/document.h"
#include "render/camera.h"
#include "render/scene.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace adit::render {

// A ray in model coordinates.
struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit
};

// The ray through a point of the picture: ndc_x, ndc_y in [-1, 1] (right,
// up), for a perspective camera whose scene origin is `scene_origin`.
Ray pick_ray(const Camera& camera, Vec3 scene_origin, float ndc_x, float ndc_y, float aspect);

struct PickHit {
  Vec3 position;         // model coordinates
  std::size_t layer = 0;  // index in scene.layers
  double distance = 0.0;  // along the ray
  std::optional<float> scalar;  // the layer's scalar interpolated at the hit
  std::string scalar_name;      // from the colour bar when the layer has scalars
};

// The nearest hit on a visible triangle layer, or nothing.
std::optional<PickHit> pick(const Scene& scene, const Ray& ray);

// Whether a visible opaque triangle layer hides `point` from `eye`: some
// triangle meets the segment between them more than `tolerance` before the
// point (so a point on a surface, such as a contour vertex on the wall
// extruded from it, is not hidden by that surface). Transparent layers do
// not hide.
bool point_hidden(const Scene& scene, Vec3 eye, Vec3 point, double tolerance);
// The triangles point_hidden tests against (visible, opaque layers): its
// cost per point.
std::size_t opaque_triangle_count(const Scene& scene);

// The values of the nearest vertex of a dataset surface to `position`:
// every point field (scalars as is; vectors and tensors by component).
struct PointValues {
  std::string surface;
  std::size_t vertex = 0;
  Vec3 vertex_position;
  double distance = 0.0;
  std::vector<std::pair<std::string, double>> values;  // "sigma1", "stress.xx", ...
};
std::optional<PointValues> values_near(const core::Document& document, Vec3 position);

}  // namespace adit::render
