// The 128^3 grid result the visualizer benchmarks share: Kirsch's stress
// around a vertical circular opening (masked) and an optional scalar field.
#pragma once

#include <adit/visualizer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace adit::bench {

// Kirsch's stress around a vertical circular opening of radius a under a
// far-field 30 MPa east-west, 15 MPa north-south and 20 MPa vertical: the
// principal axes turn around the opening, which ribbons must follow.
inline void kirsch(double x, double y, double a, double* t) {
  const double r2 = std::max(x * x + y * y, a * a), th = std::atan2(y, x);
  const double p = 22.5, q = 7.5, a2r2 = a * a / r2;
  const double srr = p * (1 - a2r2) + q * (1 - 4 * a2r2 + 3 * a2r2 * a2r2) * std::cos(2 * th);
  const double stt = p * (1 + a2r2) - q * (1 + 3 * a2r2 * a2r2) * std::cos(2 * th);
  const double srt = -q * (1 + 2 * a2r2 - 3 * a2r2 * a2r2) * std::sin(2 * th);
  const double c = std::cos(th), s = std::sin(th);
  t[0] = srr * c * c + stt * s * s - 2 * srt * s * c;
  t[1] = srr * s * s + stt * c * c + 2 * srt * s * c;
  t[2] = 20;
  t[3] = (srr - stt) * s * c + srt * (c * c - s * s);
  t[4] = 0;
  t[5] = 0;
}

// Unit spacing centred on the origin; the opening has radius 10 m.
inline VisualInput kirsch_input(int n, const std::vector<double>* scalar) {
  VisualInput input;
  Grid3D g;
  g.name = "bench";
  g.dims = {n, n, n};
  g.spacing = {1, 1, 1};
  g.origin = {-(n - 1) / 2.0, -(n - 1) / 2.0, -(n - 1) / 2.0};
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * g.point_count())};
  g.mask.assign(g.point_count(), 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t at = g.index(i, j, k);
        const Vec3 p = g.point(i, j, k);
        kirsch(p.x, p.y, 10.0, &stress.values[6 * at]);
        g.mask[at] = p.x * p.x + p.y * p.y < 100.0;
      }
  if (scalar) g.fields.set(Field{"value", FieldKind::Scalar, "MPa", *scalar});
  g.fields.set(std::move(stress));
  input.grids.push_back(std::move(g));
  return input;
}

}  // namespace adit::bench
