// The facer (thesis 3.4.3): end faces and intersection faces meshed by node
// insertion (balanced quadtree or jittered grid), constrained Delaunay
// triangulation keeping every boundary segment, odd-parity removal of
// outside triangles and Laplacian smoothing.
#pragma once

#include <adit/mesher.h>

namespace adit::facer {

class QuadtreeFacer final : public Mesher {
 public:
  std::string id() const override { return "adit.mesher.quadtree_facer"; }
  std::string name() const override { return "Quadtree facer"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  TriangleSurface mesh(const std::vector<Polyline>& inputs, const ParamValues& params,
                       Progress& progress) const override;
};

}  // namespace adit::facer
