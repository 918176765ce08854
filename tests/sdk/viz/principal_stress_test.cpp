#include <adit/viz/principal_stress.h>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace adit;
using adit::viz::SymTensor;

namespace {

Eigen::Matrix3d matrix(const SymTensor& t) {
  Eigen::Matrix3d m;
  m << t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2];
  return m;
}

}  // namespace

TEST_CASE("principal stresses agree with Eigen on random tensors", "[scalars]") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> d(-100, 100);
  for (int n = 0; n < 2000; ++n) {
    const SymTensor t{d(rng), d(rng), d(rng), d(rng), d(rng), d(rng)};
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> reference(matrix(t));
    const Eigen::Vector3d ev = reference.eigenvalues();  // ascending
    const auto values = viz::principal_values(t);
    const auto full = viz::principal_stresses(t);
    // Entries up to 100: rounding in the cubic's closed form stays far
    // below 1e-9 of that scale.
    for (int k = 0; k < 3; ++k) {
      REQUIRE(values[k] == Approx(ev[2 - k]).margin(1e-9 * 100));
      REQUIRE(full.values[k] == Approx(ev[2 - k]).margin(1e-10 * 100));
    }
    REQUIRE(values[0] >= values[1]);
    REQUIRE(values[1] >= values[2]);
    // Eigenvectors: A e = s e, unit, right-handed.
    const Eigen::Matrix3d a = matrix(t);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e(full.axes[k].x, full.axes[k].y, full.axes[k].z);
      REQUIRE((a * e - full.values[k] * e).norm() < 1e-9 * 100);
      REQUIRE(e.norm() == Approx(1.0));
    }
    REQUIRE(dot(cross(full.axes[0], full.axes[1]), full.axes[2]) == Approx(1.0));
  }
}

TEST_CASE("repeated principal stresses are handled", "[scalars]") {
  const auto hydro = viz::principal_stresses({5, 5, 5, 0, 0, 0});
  for (double s : hydro.values) CHECK(s == 5);
  const auto v = viz::principal_values({5, 5, 5, 0, 0, 0});
  for (double s : v) CHECK(s == Approx(5));
  // Axisymmetric: two equal values; the odd axis is found exactly.
  const auto axi = viz::principal_stresses({2, 7, 2, 0, 0, 0});
  CHECK(axi.values[0] == Approx(7));
  CHECK(std::abs(axi.axes[0].y) == Approx(1));
  CHECK(axi.values[1] == Approx(2));
  CHECK(axi.values[2] == Approx(2));
  const auto zero = viz::principal_values({0, 0, 0, 0, 0, 0});
  for (double s : zero) CHECK(s == 0);
}
