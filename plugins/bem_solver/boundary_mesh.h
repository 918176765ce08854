// All excavation surfaces merged into one boundary: nodes, elements and the
// per-element geometry the integrators need.
#pragma once

#include "vector_math.h"

#include <adit/geometry.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace adit::bem {

struct Element {
  std::array<std::uint32_t, 3> nodes;  // global node indices
  Vec3 centroid;
  Vec3 normal;     // n_BEM: unit, out of the rock, into the opening (= -mesh normal)
  double area = 0;
  double size = 0;  // longest edge
  std::uint32_t surface = 0;
};

struct BoundaryMesh {
  std::vector<Vec3> nodes;       // relative to `origin` (keeps mine coordinates well conditioned)
  std::vector<Element> elements;
  Vec3 origin;                   // model coordinates = nodes + origin
  std::vector<std::uint32_t> surface_node_offset;  // first global node of each surface
  std::vector<std::uint32_t> surface_element_offset;
  std::vector<std::vector<std::uint32_t>> node_elements;  // elements around each node
  double max_element_size = 0;
};

// Throws adit::Error naming the surface and triangle for empty surfaces,
// bad indices or degenerate triangles.
BoundaryMesh build_boundary_mesh(const std::vector<TriangleSurface>& surfaces);

}  // namespace adit::bem
