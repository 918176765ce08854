// Principal stresses and their directions for rock-mechanics output.
#pragma once

#include <adit/geometry.h>

#include <array>

namespace adit::bem {

struct Principal {
  std::array<double, 3> value;      // sigma1 >= sigma2 >= sigma3, compression positive
  std::array<Vec3, 3> direction;    // unit, pointing downward or horizontal
  std::array<double, 3> trend;      // degrees clockwise from north (+y), 0..360
  std::array<double, 3> plunge;     // degrees below horizontal, 0..90
};

// stress: compression positive, xx, yy, zz, xy, yz, zx; x east, y north, z up.
Principal principal_stresses(const std::array<double, 6>& stress);

}  // namespace adit::bem
