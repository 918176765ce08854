// The separate checks check_mesh() combines; internal to adit_meshcheck.
#pragma once

#include "meshcheck/mesh_check.h"

#include <vector>

namespace adit::core::meshcheck {

// Which triangles of a surface may take part in geometric tests: indices in
// range, finite corners, not degenerate (filled by check_quality).
using Usable = std::vector<std::vector<bool>>;

void check_edges(const std::vector<TriangleSurface>& surfaces, const Usable& usable,
                 const MeshCheckOptions& options, MeshCheckReport& report);
void check_quality(const std::vector<TriangleSurface>& surfaces, const MeshCheckOptions& options,
                   MeshCheckReport& report, Usable& usable);
void check_duplicate_nodes(const std::vector<TriangleSurface>& surfaces,
                           const MeshCheckOptions& options, MeshCheckReport& report);
// Reports its fraction of the intersection stage; throws Cancelled.
void check_intersections(const std::vector<TriangleSurface>& surfaces, const Usable& usable,
                         const MeshCheckOptions& options, MeshCheckReport& report, Progress& progress);

// The open edges of one surface (a < b in each), chained into boundaries.
std::vector<OpenBoundary> chain_open_edges(std::uint32_t surface, const std::vector<MeshEdge>& open);

// Signed volume of the triangles in `triangles` (indices into s.triangles),
// computed about their centroid-free origin shift for accuracy far from 0.
double signed_volume(const TriangleSurface& s, const std::vector<std::uint32_t>& triangles);

// Appends when below the limit; the count is kept by the caller.
template <class T>
void push_limited(std::vector<T>& list, const T& item, std::size_t limit) {
  if (list.size() < limit) list.push_back(item);
}

}  // namespace adit::core::meshcheck
