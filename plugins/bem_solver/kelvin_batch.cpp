#include "kelvin_batch.h"

#include <algorithm>

namespace adit::bem {

namespace {

constexpr int kLanes = 8;

// Component arrays in and out: the loops over lanes are what the compiler
// vectorises.
struct Lanes {
  double rx[kLanes], ry[kLanes], rz[kLanes], nx[kLanes], ny[kLanes], nz[kLanes];
  double value[9][kLanes];

  // 1 / |r| and the unit vector d = r / |r| of lane l, rounded as in
  // kelvin_kernels.h.
  double direction(int l, double (&d)[3]) const {
    const double r2 = rx[l] * rx[l] + ry[l] * ry[l] + rz[l] * rz[l];
    const double inv_r = 1.0 / std::sqrt(r2);
    d[0] = rx[l] * inv_r, d[1] = ry[l] * inv_r, d[2] = rz[l] * inv_r;
    return inv_r;
  }
};

// kelvin_t() lane by lane.
struct TractionLanes : Lanes {
  void evaluate(const ElasticConstants& c) {
    const double b = 1.0 - 2.0 * c.nu;
    for (int l = 0; l < kLanes; ++l) {
      double d[3];
      const double inv_r = direction(l, d);
      const double nn[3] = {nx[l], ny[l], nz[l]};
      const double drdn = d[0] * nn[0] + d[1] * nn[1] + d[2] * nn[2];
      const double ft = c.ct * inv_r * inv_r;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double delta = i == j ? 1.0 : 0.0;
          value[3 * i + j][l] =
              ft * (drdn * (b * delta + 3.0 * d[i] * d[j]) - b * (d[i] * nn[j] - d[j] * nn[i]));
        }
    }
  }
};

// kelvin_u() lane by lane.
struct DisplacementLanes : Lanes {
  void evaluate(const ElasticConstants& c) {
    const double a = 3.0 - 4.0 * c.nu;
    for (int l = 0; l < kLanes; ++l) {
      double d[3];
      const double inv_r = direction(l, d);
      const double fu = c.cu * inv_r;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double delta = i == j ? 1.0 : 0.0;
          value[3 * i + j][l] = fu * (a * delta + d[i] * d[j]);
        }
    }
  }
};

}  // namespace

std::size_t KelvinBatch::add(Vec3 r, Vec3 n) {
  if (3 * queued_ == r_.size()) {
    const std::size_t room = std::max<std::size_t>(64, 2 * queued_);
    r_.resize(3 * room);
    n_.resize(3 * room);
  }
  double* rk = r_.data() + 3 * queued_;
  double* nk = n_.data() + 3 * queued_;
  rk[0] = r.x, rk[1] = r.y, rk[2] = r.z;
  nk[0] = n.x, nk[1] = n.y, nk[2] = n.z;
  return queued_++;
}

template <class L>
void KelvinBatch::evaluate(const ElasticConstants& c) {
  values_.resize(9 * queued_);
  L lanes;
  for (std::size_t k0 = 0; k0 < queued_; k0 += kLanes) {
    const int used = static_cast<int>(std::min<std::size_t>(kLanes, queued_ - k0));
    for (int l = 0; l < kLanes; ++l) {
      // Unused lanes get a harmless pair (no division by zero).
      const double* r = l < used ? r_.data() + 3 * (k0 + l) : nullptr;
      const double* n = l < used ? n_.data() + 3 * (k0 + l) : nullptr;
      lanes.rx[l] = r ? r[0] : 1.0, lanes.ry[l] = r ? r[1] : 0.0, lanes.rz[l] = r ? r[2] : 0.0;
      lanes.nx[l] = n ? n[0] : 1.0, lanes.ny[l] = n ? n[1] : 0.0, lanes.nz[l] = n ? n[2] : 0.0;
    }
    lanes.evaluate(c);
    for (int l = 0; l < used; ++l)
      for (int m = 0; m < 9; ++m) values_[9 * (k0 + l) + m] = lanes.value[m][l];
  }
}

void KelvinBatch::evaluate_tractions(const ElasticConstants& c) {
  evaluate<TractionLanes>(c);
}
void KelvinBatch::evaluate_displacements(const ElasticConstants& c) {
  evaluate<DisplacementLanes>(c);
}

}  // namespace adit::bem
