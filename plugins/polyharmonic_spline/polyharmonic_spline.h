// The polyharmonic spline with a linear polynomial term, global and exact:
//   s(x) = sum_i w_i phi(|x - x_i|) + a0 + a . x,  phi = r (order 1, the 3D
//   biharmonic spline, the thin-plate spline's analogue in 3D) or r^3
//   (order 3, triharmonic),
// minimising the spline's bending energy among interpolants. Reproduces
// linear fields exactly. One dense system over all points (rbf_model.h), so
// it is refused above `max_points` (default 4,000: 128 MB, ~10 s); for
// larger sets use the localized Hardy multiquadric.
#pragma once

#include <adit/interpolator.h>

namespace adit::polyharmonic_spline {

class PolyharmonicSpline : public Interpolator {
 public:
  std::string id() const override { return "adit.interpolator.polyharmonic_spline"; }
  std::string name() const override { return "Thin-plate / polyharmonic spline"; }
  std::string description() const override;
  std::vector<ParamDesc> parameters() const override;
  bool exact() const override { return true; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                   const ParamValues& params, Progress& progress) const override;
};

}  // namespace adit::polyharmonic_spline
