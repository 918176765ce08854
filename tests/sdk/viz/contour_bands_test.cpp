#include <adit/viz/contour_bands.h>

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

TEST_CASE("contour levels and band lookup", "[scalars]") {
  const viz::ContourLevels levels(0, 10, 5);
  CHECK(levels.levels() == std::vector<double>{0, 2, 4, 6, 8, 10});
  CHECK(levels.band_of(-3) == 0);
  CHECK(levels.band_of(1.9) == 0);
  CHECK(levels.band_of(2.0) == 1);
  CHECK(levels.band_of(9.9) == 4);
  CHECK(levels.band_of(42) == 4);
  CHECK(levels.band_value(2) == 5);
  CHECK_THROWS_AS(viz::ContourLevels(0, 1, 0), Error);
  CHECK_THROWS_AS(viz::ContourLevels(2, 1, 3), Error);
  CHECK_NOTHROW(viz::ContourLevels(3, 3, 4));  // a constant field is one band
}

TEST_CASE("a triangle split into bands keeps its area and its band limits", "[scalars]") {
  // Value = x on the triangle (0,0)-(10,0)-(0,10): bands of width 2.
  const viz::ContourVertex corner[3] = {{{0, 0, 0}, {0, 0, 1}, 0}, {{10, 0, 0}, {0, 0, 1}, 10}, {{0, 10, 0}, {0, 0, 1}, 0}};
  const viz::ContourLevels levels(0, 10, 5);
  RenderMesh out;
  viz::append_banded_triangle(corner, levels, out);
  // Every piece keeps the true value (= x) at its corners, all within one
  // band; the band is named by the corners' mean.
  auto band_of_piece = [&](std::size_t t) {
    const double mean = (out.scalars[out.indices[t]] + out.scalars[out.indices[t + 1]] + out.scalars[out.indices[t + 2]]) / 3.0;
    return levels.band_of(mean);
  };
  double area = 0, top = 0;
  for (std::size_t t = 0; t < out.indices.size(); t += 3) {
    const Vec3 a = out.positions[out.indices[t]], b = out.positions[out.indices[t + 1]], c = out.positions[out.indices[t + 2]];
    const Vec3 n = cross(b - a, c - a);
    CHECK(n.z >= 0);  // winding kept
    area += 0.5 * n.z;
    const int band = band_of_piece(t);
    if (band == 4) top += 0.5 * n.z;
    for (int k = 0; k < 3; ++k) {
      const double x = out.positions[out.indices[t + k]].x;
      REQUIRE(out.scalars[out.indices[t + k]] == Approx(x).margin(1e-6));
      REQUIRE(x >= 2 * band - 1e-12);
      REQUIRE(x <= 2 * band + 2 + 1e-12);
    }
  }
  CHECK(area == Approx(50));
  // The band [8, 10] is the corner triangle of legs 2: area 2.
  CHECK(top == Approx(2));
  RenderMesh lines;
  viz::append_contour_segments(corner, levels, lines);
  CHECK(lines.indices.size() == 2 * 4);  // levels 2, 4, 6, 8 cross; 0 and 10 touch corners only
  for (std::size_t v = 0; v < lines.positions.size(); ++v) CHECK(lines.positions[v].x == Approx(lines.scalars[v]));
}
