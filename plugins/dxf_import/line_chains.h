// Joins LINE and ARC pieces of one layer into polylines where their ends
// meet (within a tolerance), stopping at branches; a chain that returns to
// its start is closed.
#pragma once

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::dxf {

struct Piece {
  std::string layer;
  std::string name;
  std::vector<Vec3> points;  // at least two
};

// Deterministic: chains start at the first piece (in input order) with a
// free or branching end; closed loops start at their first piece.
std::vector<Polyline> join_pieces(const std::vector<Piece>& pieces, double tolerance);

}  // namespace adit::dxf
