#include "chebyshev_box.h"

#include <adit/error.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace adit::bem {

namespace {

constexpr int kMaxPoints = 12;

struct ChebyshevNodes {
  std::array<double, kMaxPoints> x{}, inv_denominator{};
};

const ChebyshevNodes& nodes_of(int p) {
  static const std::array<ChebyshevNodes, kMaxPoints + 1> table = [] {
    std::array<ChebyshevNodes, kMaxPoints + 1> t{};
    const double pi = 3.14159265358979323846;
    for (int n = 1; n <= kMaxPoints; ++n) {
      for (int k = 0; k < n; ++k) t[n].x[k] = std::cos((2 * k + 1) * pi / (2 * n));
      for (int k = 0; k < n; ++k) {
        double d = 1;
        for (int j = 0; j < n; ++j)
          if (j != k) d *= t[n].x[k] - t[n].x[j];
        t[n].inv_denominator[k] = 1.0 / d;
      }
    }
    return t;
  }();
  return table[p];
}

// Lagrange basis at the p Chebyshev nodes, at xi.
void lagrange(int p, double xi, double* out) {
  const ChebyshevNodes& n = nodes_of(p);
  for (int k = 0; k < p; ++k) {
    double v = n.inv_denominator[k];
    for (int j = 0; j < p; ++j)
      if (j != k) v *= xi - n.x[j];
    out[k] = v;
  }
}

}  // namespace

ChebyshevBox::ChebyshevBox(const Box& box, int points_per_axis) : p_(points_per_axis) {
  if (p_ < 1 || p_ > kMaxPoints)
    throw Error("Chebyshev interpolation: 1 to " + std::to_string(kMaxPoints) +
                " points per axis, got " + std::to_string(p_));
  centre_ = 0.5 * (box.lo + box.hi);
  half_ = 0.5 * (box.hi - box.lo);
  const double floor = 1e-3 * std::max({half_.x, half_.y, half_.z, 1e-300});
  half_ = {std::max(half_.x, floor), std::max(half_.y, floor), std::max(half_.z, floor)};
}

Vec3 ChebyshevBox::node(int m) const {
  const ChebyshevNodes& n = nodes_of(p_);
  const int i = m / (p_ * p_), j = (m / p_) % p_, k = m % p_;
  return {centre_.x + half_.x * n.x[i], centre_.y + half_.y * n.x[j], centre_.z + half_.z * n.x[k]};
}

void ChebyshevBox::weights(Vec3 x, double* w) const {
  double lx[kMaxPoints], ly[kMaxPoints], lz[kMaxPoints];
  lagrange(p_, (x.x - centre_.x) / half_.x, lx);
  lagrange(p_, (x.y - centre_.y) / half_.y, ly);
  lagrange(p_, (x.z - centre_.z) / half_.z, lz);
  for (int i = 0; i < p_; ++i)
    for (int j = 0; j < p_; ++j) {
      const double a = lx[i] * ly[j];
      double* row = w + (i * p_ + j) * p_;
      for (int k = 0; k < p_; ++k) row[k] = a * lz[k];
    }
}

}  // namespace adit::bem
