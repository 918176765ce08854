#include <adit/viz/grid_sampler.h>
#include <adit/viz/principal_stress.h>

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

Grid3D linear_grid(std::vector<double>& values) {
  Grid3D g;
  g.name = "g";
  g.dims = {5, 4, 3};
  g.origin = {1e6, 2e6, -500};
  g.spacing = {2, 1, 4};
  values.clear();
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) values.push_back(3.0 * i - 2.0 * j + 0.5 * k + 7);
  return g;
}

// The grid's linear field at a world point.
double exact(const Grid3D& g, Vec3 p) {
  return 3.0 * (p.x - g.origin.x) / 2 - 2.0 * (p.y - g.origin.y) + 0.5 * (p.z - g.origin.z) / 4 + 7;
}

}  // namespace

TEST_CASE("trilinear sampling reproduces linear fields and rejects outside points", "[scalars]") {
  std::vector<double> values;
  const Grid3D g = linear_grid(values);
  const viz::GridSampler sampler(g);
  auto value = [&](std::size_t n) { return values[n]; };
  for (Vec3 offset : {Vec3{0, 0, 0}, Vec3{8, 3, 8}, Vec3{3.3, 1.7, 5.9}, Vec3{7.999, 0.001, 0.5}}) {
    const Vec3 p = g.origin + offset;
    CHECK(sampler.sample(p, value) == Approx(exact(g, p)).epsilon(1e-12));
  }
  CHECK(std::isnan(sampler.sample(g.origin + Vec3{8.01, 1, 1}, value)));
  CHECK(std::isnan(sampler.sample(g.origin + Vec3{1, -0.01, 1}, value)));
}

TEST_CASE("openings: no value inside, linear extrapolation from the rock side", "[scalars]") {
  std::vector<double> values;
  Grid3D g = linear_grid(values);
  g.mask.assign(g.point_count(), 0);
  // Open the whole i >= 3 half; garbage there.
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 3; i < 5; ++i) {
        g.mask[g.index(i, j, k)] = 1;
        values[g.index(i, j, k)] = 1e9;
      }
  const viz::GridSampler sampler(g);
  auto value = [&](std::size_t n) { return values[n]; };
  // At i = 3 the extrapolation 2 v(2) - v(1) is exact for a linear field.
  CHECK(sampler.value_or_extrapolated(3, 1, 1, value) == Approx(exact(g, g.point(3, 1, 1))));
  // Deeper inside no neighbour is rock.
  CHECK(std::isnan(sampler.value_or_extrapolated(4, 1, 1, value)));
  // Between i = 2 and 3 the rock fraction is 1 - t: values up to t = 0.5.
  const Vec3 near = g.point(2, 1, 1) + Vec3{0.8, 0.3, 1.1};  // t = 0.4
  CHECK(sampler.sample(near, value) == Approx(exact(g, near)));
  CHECK(std::isnan(sampler.sample(g.point(2, 1, 1) + Vec3{1.2, 0, 0}, value)));  // t = 0.6
  viz::GridSampler::Cell cell;
  REQUIRE(sampler.locate(near, cell));
  CHECK(sampler.rock_fraction(cell) == Approx(0.6));
}

TEST_CASE("invalid grids are adit::Errors naming the grid", "[scalars]") {
  Grid3D g;
  g.name = "bad";
  CHECK_THROWS_WITH(viz::GridSampler(g), Catch::Contains("bad"));
  g.dims = {2, 2, 2};
  g.mask.assign(3, 0);
  CHECK_THROWS_WITH(viz::GridSampler(g), Catch::Contains("mask"));
  g.mask.clear();
  g.spacing = {1, 0, 1};
  CHECK_THROWS_WITH(viz::GridSampler(g), Catch::Contains("spacing"));
}

namespace {

// A 6 x 5 x 4 grid of unit spacing whose points with i < 2 are an opening.
Grid3D grid_with_opening() {
  Grid3D g;
  g.name = "walled";
  g.dims = {6, 5, 4};
  g.origin = {1e6, 2e6, -500};
  g.spacing = {1, 1, 1};
  g.mask.assign(g.point_count(), 0);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 2; ++i) g.mask[g.index(i, j, k)] = 1;
  return g;
}

// A stress field linear in position, with principal axes that turn.
viz::SymTensor linear_stress(double i, double j, double k) {
  return {20 + 3 * i, 12 - 2 * j, 8 + k, 4 - 1.5 * i + j, 0.5 * k - 1, 2 + 0.7 * i};
}

}  // namespace

TEST_CASE("derived values are extrapolated from the extrapolated stress, so they stay physical", "[scalars]") {
  Grid3D g = grid_with_opening();
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) {
        const viz::SymTensor t = linear_stress(i, j, k);
        stress.values.insert(stress.values.end(), t.begin(), t.end());
      }
  g.fields.set(stress);
  const viz::GridSampler sampler(g);
  const std::size_t n = g.point_count();
  // A linear tensor field is extrapolated exactly, so sigma1 at an opening
  // point is the exact tensor's sigma1: extrapolating sigma1 itself is not.
  const auto sigma1 = viz::ScalarSource::resolve(g.fields, "sigma1", n, "test");
  const double exact = viz::principal_values(linear_stress(1, 2, 1))[0];
  CHECK(sampler.value_or_extrapolated(1, 2, 1, sigma1) == Approx(exact).epsilon(1e-12));
  auto as_values = [&](std::size_t item) { return sigma1.at(item); };
  CHECK(std::abs(sampler.value_or_extrapolated(1, 2, 1, as_values) - exact) > 1e-6);
  // A stored sigma1 beside the tensor (as a solve's grid has) takes the same path.
  FieldSet stored = g.fields;
  Field s1{"sigma1", FieldKind::Scalar, "MPa", {}};
  for (std::size_t p = 0; p < n; ++p) s1.values.push_back(sigma1.at(p));
  stored.set(s1);
  const auto stored_sigma1 = viz::ScalarSource::resolve(stored, "sigma1", n, "test");
  CHECK(sampler.value_or_extrapolated(1, 2, 1, stored_sigma1) == Approx(exact).epsilon(1e-12));
  // Everywhere in the mixed cells: sigma1 >= sigma2 >= sigma3 and shear >= 0.
  const auto sigma2 = viz::ScalarSource::resolve(g.fields, "sigma2", n, "test");
  const auto sigma3 = viz::ScalarSource::resolve(g.fields, "sigma3", n, "test");
  const auto shear = viz::ScalarSource::resolve(g.fields, "max_shear", n, "test");
  for (double x = 1.0; x <= 2.0; x += 0.125)
    for (double y = 0; y <= 4; y += 0.5) {
      viz::GridSampler::Cell cell;
      REQUIRE(sampler.locate(g.origin + Vec3{x, y, 1.5}, cell));
      const double a = sampler.interpolate(cell, sigma1), b = sampler.interpolate(cell, sigma2),
                   c = sampler.interpolate(cell, sigma3);
      REQUIRE(a >= b);
      REQUIRE(b >= c);
      REQUIRE(sampler.interpolate(cell, shear) >= 0);
    }
}

TEST_CASE("a scalar with nothing to derive from is extrapolated within the rock's values", "[scalars]") {
  // A strength factor falling steeply towards the opening: 0.1 at the wall
  // (i = 2), 1 one step out. Linear extrapolation would put -0.8 at i = 1.
  Grid3D g = grid_with_opening();
  Field factor{"strength_factor", FieldKind::Scalar, "", std::vector<double>(g.point_count(), 1.5)};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j) {
      factor.values[g.index(2, j, k)] = 0.1;
      factor.values[g.index(3, j, k)] = 1.0;
    }
  g.fields.set(factor);
  const viz::GridSampler sampler(g);
  const auto sf = viz::ScalarSource::resolve(g.fields, "strength_factor", g.point_count(), "test");
  auto as_values = [&](std::size_t item) { return sf.at(item); };
  CHECK(sampler.value_or_extrapolated(1, 2, 1, as_values) == Approx(-0.8));  // what the cause was
  CHECK(sampler.value_or_extrapolated(1, 2, 1, sf) == Approx(0.1));
  for (double x = 1.0; x <= 3.0; x += 0.0625) {
    viz::GridSampler::Cell cell;
    REQUIRE(sampler.locate(g.origin + Vec3{x, 2.3, 1.5}, cell));
    const double v = sampler.interpolate(cell, sf);
    REQUIRE(v >= 0.1 - 1e-12);
    REQUIRE(v <= 1.5 + 1e-12);
  }
}
