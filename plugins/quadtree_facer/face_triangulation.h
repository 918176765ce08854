// Constrained Delaunay triangulation of a face (CGAL): every boundary
// segment is kept as an edge, interior nodes are added, and triangles
// outside the region (odd-parity rule on their centroids) are dropped.
#pragma once

#include "face_geometry.h"

#include <array>
#include <cstdint>
#include <vector>

namespace adit::facer {

struct FaceMesh {
  std::vector<Point2> nodes;
  std::vector<bool> on_boundary;  // boundary nodes never move
  // Counter-clockwise in the plane; region code (1 or 2) of each triangle.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<int> region;
};

// Boundary loops' node_ids must index `nodes` (the first nodes of `nodes`
// are the boundary points); `interior` are appended. Where two boundary
// segments cross, CGAL adds the crossing point as a new boundary node.
FaceMesh triangulate_face(const std::vector<Loop2>& loops, std::vector<Point2> nodes,
                          const std::vector<Point2>& interior);

// The same boundary with the mesh's interior nodes (e.g. after smoothing)
// triangulated afresh, so the triangles are Delaunay for the moved nodes.
FaceMesh retriangulate(const std::vector<Loop2>& loops, const FaceMesh& mesh);

// Laplacian smoothing (thesis 3.4.3) of nodes not on the boundary: each
// moves to the mean of its neighbours, unless that would fold a triangle.
void smooth(FaceMesh& mesh, int iterations);

}  // namespace adit::facer
