// TetGen's intersection detection (`tetgen -d`) as an independent second
// opinion on intersections. It runs as a child process: Debian's libtet
// crashes uncatchably on some self-intersecting input, and the program
// exits 0 whatever it finds, so its output is read instead.
//
// Known difference: TetGen first merges coincident points, so surfaces that
// only touch at shared node positions are not reported by it; the CGAL
// check reports them.
#pragma once

#include "meshcheck/mesh_check.h"

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::core {

// TetGen's pair count is its own (it counts facet pairs during its
// recovery, several times more than the triangle pairs found by CGAL), so
// the comparable result is the set of triangles it lists as intersecting.
struct TetgenOpinion {
  bool ran = false;                // false: program missing, crashed or said nothing we know
  long long intersecting_pairs = 0;  // as TetGen reports it
  std::vector<MeshTriangleRef> intersecting_triangles;  // sorted, unique
  std::string message;             // why it did not run, or its summary line
};

// The triangles taking part in the report's intersecting pairs, sorted and
// unique: what to compare with TetgenOpinion::intersecting_triangles.
std::vector<MeshTriangleRef> triangles_in_pairs(const MeshCheckReport& report);

// The program from the build's configuration, else "tetgen" on PATH.
std::string default_tetgen_program();

TetgenOpinion tetgen_intersection_opinion(const std::vector<TriangleSurface>& surfaces,
                                          const std::string& program = default_tetgen_program());

}  // namespace adit::core
