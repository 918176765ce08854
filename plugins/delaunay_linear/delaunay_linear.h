// Piecewise-linear interpolation on the Delaunay tetrahedralization of the
// data points (TetGen): inside a tetrahedron, the barycentric blend of its
// four corner values. Exact at the data points and reproduces linear fields
// exactly inside the convex hull. Outside the hull the value is the nearest
// data point's (finite everywhere, so grids can be written; the hull's edge
// shows as a kink). Points are located by a visibility walk from a
// tetrahedron at the nearest data point. Needs 4 points not all coplanar.
#pragma once

#include <adit/interpolator.h>

namespace adit::delaunay_linear {

class DelaunayLinear : public Interpolator {
 public:
  std::string id() const override { return "adit.interpolator.delaunay_linear"; }
  std::string name() const override { return "Linear on a Delaunay tetrahedralization"; }
  std::string description() const override;
  bool exact() const override { return true; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::delaunay_linear
