// The stress tensor at any point of a grid: the six components interpolated
// trilinearly (opening corners extrapolated from the rock), never the
// eigenvectors, which have no consistent sign to interpolate.
#pragma once

#include <adit/viz/grid_sampler.h>
#include <adit/viz/principal_stress.h>

#include <adit/grid.h>

namespace adit::trajectory_ribbons {

class TensorSampler {
 public:
  // Throws adit::Error naming the grid if `field` is not a tensor field of it.
  TensorSampler(const Grid3D& grid, const std::string& field);
  // False outside the grid or inside an opening (rock fraction below 0.5).
  bool sample(Vec3 p, viz::SymTensor& t) const;
  const viz::GridSampler& grid_sampler() const { return sampler_; }
  const std::string& unit() const { return unit_; }

 private:
  viz::GridSampler sampler_;
  const double* values_;
  std::string unit_;
};

// The unit major principal direction of t (sign arbitrary), computed in
// closed form from the null space of t - sigma1 I; `values` gets the
// principal stresses. Cheap: the integrator calls it at every stage.
Vec3 major_direction(const viz::SymTensor& t, std::array<double, 3>& values);

}  // namespace adit::trajectory_ribbons
