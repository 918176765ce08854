#include <adit/viz/principal_stress.h>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <algorithm>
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

TEST_CASE("principal axes follow the one convention and rebuild the tensor", "[scalars]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-100, 100);
  std::uniform_int_distribution<int> pick(0, 3);
  for (int n = 0; n < 5000; ++n) {
    SymTensor t{d(rng), d(rng), d(rng), d(rng), d(rng), d(rng)};
    // Every fourth tensor has an axis exactly horizontal or vertical.
    if (pick(rng) == 0) t[4] = t[5] = 0;
    const auto p = viz::principal_stresses(t);
    REQUIRE(p.values[0] >= p.values[1]);
    REQUIRE(p.values[1] >= p.values[2]);
    // Right-handed, e3 = e1 x e2, each unit.
    REQUIRE(dot(cross(p.axes[0], p.axes[1]), p.axes[2]) == Approx(1.0).epsilon(1e-14));
    for (int k = 0; k < 3; ++k) REQUIRE(dot(p.axes[k], p.axes[k]) == Approx(1.0).epsilon(1e-14));
    // Sign rule: sigma1 and sigma2 point down, or north (east) when horizontal.
    for (int k = 0; k < 2; ++k) {
      const Vec3 e = p.axes[k];
      const bool down = e.z < -1e-12, level = std::abs(e.z) <= 1e-12;
      REQUIRE((down || (level && (e.y > 1e-12 || (std::abs(e.y) <= 1e-12 && e.x > 0)))));
      REQUIRE(viz::trend_plunge(e).plunge >= 0);
    }
    // R diag(values) R^T rebuilds the tensor to 1e-12 of its largest entry.
    double rebuilt[6] = {0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = p.axes[k];
      const double l = p.values[k];
      rebuilt[0] += l * u.x * u.x, rebuilt[1] += l * u.y * u.y, rebuilt[2] += l * u.z * u.z;
      rebuilt[3] += l * u.x * u.y, rebuilt[4] += l * u.y * u.z, rebuilt[5] += l * u.z * u.x;
    }
    double scale = 0;
    for (double c : t) scale = std::max(scale, std::abs(c));
    for (int c = 0; c < 6; ++c) REQUIRE(std::abs(rebuilt[c] - t[c]) <= 1e-12 * scale);
  }
}

TEST_CASE("trend and plunge describe the axis as a line in the lower hemisphere", "[scalars]") {
  const double h = std::sqrt(0.5);
  // Down to the west at 45 degrees, given either way.
  for (const Vec3 u : {Vec3{-h, 0, -h}, Vec3{h, 0, h}}) {
    const viz::TrendPlunge tp = viz::trend_plunge(u);
    CHECK(tp.trend == Approx(270));
    CHECK(tp.plunge == Approx(45));
  }
  CHECK(viz::trend_plunge({0, 0, 1}).plunge == Approx(90));
  CHECK(viz::trend_plunge({0, 0, 1}).trend == 0);
  // Horizontal: the northern end, rounding in z ignored.
  CHECK(viz::trend_plunge({0.5, -std::sqrt(0.75), 1e-17}).trend == Approx(150 + 180));
  CHECK(viz::trend_plunge({1, 0, 0}).trend == Approx(90));
  CHECK(viz::trend_plunge({-1, 0, 0}).trend == Approx(90));
  CHECK(viz::lower_hemisphere({0, -1, 1e-17}) == Vec3{-0.0, 1, -1e-17});
}
