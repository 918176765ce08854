// The mesh check every solve passes first. A boundary-element solve of a
// leaky, inside-out, self-intersecting or doubled surface runs to the end and
// returns plausible-looking but wrong stresses, so such meshes are refused
// before any plugin sees them, with the defects named. Triangle shape (the
// aspect-ratio limit) costs accuracy, not correctness: it is a warning.
#pragma once

#include "meshcheck/mesh_check.h"

#include <adit/geometry.h>
#include <adit/progress.h>

#include <string>
#include <vector>

namespace adit::core {

// Thrown when the meshes are not fit to solve; what() and lines() name each
// defect with its surface and up to three examples.
class DefectiveMesh : public Error {
 public:
  explicit DefectiveMesh(std::vector<std::string> lines);
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

// True when nothing in the report makes a solve wrong (every defect of
// MeshCheckReport::valid() except triangles over the aspect-ratio limit).
bool fit_to_solve(const MeshCheckReport& report);

// One line per kind of defect that makes a solve wrong, naming the surface
// and a few examples ("'hall': 2 holes, e.g. a hole of 12 edges at node 5").
std::vector<std::string> solve_defects(const MeshCheckReport& report,
                                       const std::vector<TriangleSurface>& surfaces);

// Checks the surfaces a solve is about to analyse. Throws DefectiveMesh when
// they are not fit to solve, and adit::Cancelled when progress is cancelled;
// returns warnings (shape over the aspect-ratio limit) otherwise.
std::vector<std::string> refuse_defective_meshes(const std::vector<TriangleSurface>& surfaces,
                                                 Progress& progress);

}  // namespace adit::core
