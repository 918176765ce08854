// Interior node insertion for a face (thesis 3.4.3): a balanced quadtree
// or a jittered grid with a minimum-distance filter. Nodes are kept only in
// the face region and away from its boundary, so no sliver forms there.
#pragma once

#include "face_geometry.h"

#include <cstdint>
#include <vector>

namespace adit::facer {

// A quadtree box: level 0 is the root square; (i, j) index the 2^level
// boxes of that level across and up.
struct QuadBox {
  int level = 0;
  long long i = 0, j = 0;
  bool operator<(const QuadBox& o) const {
    return level != o.level ? level < o.level : (i != o.i ? i < o.i : j < o.j);
  }
};

struct Quadtree {
  Point2 corner;     // lower-left of the root square
  double size = 0;   // root side length
  std::vector<QuadBox> leaves;
  double box_size(int level) const { return size / static_cast<double>(1LL << level); }
};

// Boxes are split until each holds at most one boundary node and is no
// larger than `element_size`, then balanced: leaves sharing an edge or a
// corner differ by at most one level.
Quadtree balanced_quadtree(const std::vector<Loop2>& loops, double element_size);

// Corners of the quadtree's leaves that lie in the face region at least
// 0.6 box sizes from the boundary.
std::vector<Point2> quadtree_nodes(const std::vector<Loop2>& loops, double element_size);

// One node tried (up to five times) in each cell of a grid of spacing
// `element_size`, kept if in the region, at least min_distance *
// element_size from every other node and half that from the boundary.
// Pseudo-random from `seed`, so the same input gives the same nodes.
std::vector<Point2> grid_nodes(const std::vector<Loop2>& loops, double element_size, double min_distance,
                               std::uint32_t seed);

}  // namespace adit::facer
