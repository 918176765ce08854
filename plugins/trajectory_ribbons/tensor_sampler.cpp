#include "tensor_sampler.h"

#include <adit/error.h>

#include <cmath>

namespace adit::trajectory_ribbons {

TensorSampler::TensorSampler(const Grid3D& grid, const std::string& field) : sampler_(grid) {
  const Field* f = grid.fields.find(field);
  if (!f || f->kind != FieldKind::SymTensor) {
    std::string list;
    for (const Field& g : grid.fields.fields)
      if (g.kind == FieldKind::SymTensor) list += (list.empty() ? "'" : ", '") + g.name + "'";
    throw Error("grid '" + grid.name + "': no tensor field named '" + field + "' (tensor fields: " +
                (list.empty() ? std::string("none") : list) + ")");
  }
  if (f->values.size() != 6 * grid.point_count())
    throw Error("grid '" + grid.name + "': field '" + field + "' has " + std::to_string(f->values.size() / 6) +
                " tensors, expected " + std::to_string(grid.point_count()));
  values_ = f->values.data();
  unit_ = f->unit;
}

bool TensorSampler::sample(Vec3 p, viz::SymTensor& t) const {
  viz::GridSampler::Cell cell;
  if (!sampler_.locate(p, cell)) return false;
  if (sampler_.rock_fraction(cell) < 0.5) return false;
  for (int c = 0; c < 6; ++c) {
    t[c] = sampler_.interpolate(cell, [&](std::size_t n) { return values_[6 * n + c]; });
    if (!std::isfinite(t[c])) return false;
  }
  return true;
}

Vec3 major_direction(const viz::SymTensor& t, std::array<double, 3>& values) {
  values = viz::principal_values(t);
  const double s = values[0];
  const Vec3 r0{t[0] - s, t[3], t[5]}, r1{t[3], t[1] - s, t[4]}, r2{t[5], t[4], t[2] - s};
  // The eigenvector is orthogonal to every row; the largest cross product of
  // two rows is the best conditioned estimate.
  const Vec3 c[3] = {cross(r0, r1), cross(r1, r2), cross(r2, r0)};
  int best = 0;
  for (int n = 1; n < 3; ++n)
    if (dot(c[n], c[n]) > dot(c[best], c[best])) best = n;
  const double length = std::sqrt(dot(c[best], c[best]));
  if (!(length > 0)) return {0, 0, 0};
  return (1.0 / length) * c[best];
}

}  // namespace adit::trajectory_ribbons
