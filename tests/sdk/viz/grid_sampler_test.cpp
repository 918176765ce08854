#include <adit/viz/grid_sampler.h>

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
