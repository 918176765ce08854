// Open edges of a triangle surface: edges used by exactly one triangle,
// with the direction that triangle runs them.
#pragma once

#include <adit/geometry.h>

#include <cstdint>
#include <vector>

namespace adit::core {

struct OpenEdge {
  std::uint32_t from = 0, to = 0;  // as the triangle runs it
  std::size_t triangle = 0;
};

// In a deterministic order (by triangle, then edge).
std::vector<OpenEdge> open_edges(const TriangleSurface& surface);

}  // namespace adit::core
