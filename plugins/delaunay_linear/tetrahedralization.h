// The Delaunay tetrahedralization of a point set, by TetGen (no Steiner
// points: every input point is a vertex, with its input index), with the
// neighbour of each tetrahedron across each face.
#pragma once

#include <adit/geometry.h>

#include <array>
#include <string>
#include <vector>

namespace adit::delaunay_linear {

struct Tetrahedralization {
  std::vector<std::array<int, 4>> tetrahedra;  // point indices
  // neighbours[t][i]: the tetrahedron across the face opposite vertex i, -1 on the hull.
  std::vector<std::array<int, 4>> neighbours;
};

// Throws adit::Error ("<component>: ...") when TetGen fails or finds no
// tetrahedron (all points coplanar).
Tetrahedralization delaunay_tetrahedralization(const std::vector<Vec3>& points, const std::string& component);

}  // namespace adit::delaunay_linear
