#include "isosurface_visualizer.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

// Stress on an n^3 grid of unit spacing: sxx = x, syy = 1, szz = 2, no
// shear, so sigma1 = x where x > 2. Points within 3 of the centre are an
// opening whose stored values are garbage.
Grid3D stressed_grid_with_opening(int n) {
  Grid3D g;
  g.name = "box";
  g.dims = {n, n, n};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  g.mask.assign(g.point_count(), 0);
  const Vec3 c{n / 2.0 - 0.5, n / 2.0 - 0.5, n / 2.0 - 0.5};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 d = g.point(i, j, k) - c;
        const bool inside = dot(d, d) < 9.0;
        g.mask[g.index(i, j, k)] = inside;
        const double x = inside ? 1e6 : i;
        stress.values.insert(stress.values.end(), {x, 1, 2, 0, 0, 0});
      }
  g.fields.set(stress);
  return g;
}

}  // namespace

TEST_CASE("isosurface of a stress component meets the opening wall", "[marching_cubes]") {
  VisualInput input;
  input.grids.push_back(stressed_grid_with_opening(14));
  ParamValues params;
  params.set("field", std::string("sxx"));
  params.set("values", std::string("6.5, 9.25"));
  SilentProgress progress;
  const RenderGeometry geometry = marching_cubes::IsosurfaceVisualizer().build(input, params, progress);
  REQUIRE(geometry.triangle_meshes.size() == 2);
  CHECK(geometry.scalar_name == "sxx");
  CHECK(geometry.scalar_unit == "MPa");
  const double isos[2] = {6.5, 9.25};
  for (int s = 0; s < 2; ++s) {
    const RenderMesh& m = geometry.triangle_meshes[s];
    REQUIRE(!m.indices.empty());
    REQUIRE(m.scalars.size() == m.positions.size());
    // Linear extrapolation reproduces the linear field exactly, so the
    // garbage inside the opening never shows: the surface stays on x = iso.
    for (const Vec3& p : m.positions) REQUIRE(std::abs(p.x - isos[s]) < 1e-9);
    for (float v : m.scalars) REQUIRE(v == static_cast<float>(isos[s]));
    for (auto i : m.indices) REQUIRE(i < m.positions.size());
  }
  // The plane x = 6.5 crosses the opening (radius 3 about 6.5), so part of
  // it is missing: less area than the full 13 x 13 section.
  double area = 0;
  const RenderMesh& m = geometry.triangle_meshes[0];
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3 n = cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                         m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
    area += 0.5 * std::sqrt(dot(n, n));
  }
  CHECK(area < 13.0 * 13.0 - 10.0);
  CHECK(area > 13.0 * 13.0 - M_PI * 9.0 - 10.0);
}

TEST_CASE("isosurface count spreads values over the range of sigma1", "[marching_cubes]") {
  VisualInput input;
  input.grids.push_back(stressed_grid_with_opening(10));
  ParamValues params;
  params.set("count", 3LL);
  SilentProgress progress;
  const RenderGeometry geometry = marching_cubes::IsosurfaceVisualizer().build(input, params, progress);
  REQUIRE(geometry.triangle_meshes.size() == 3);
  // sigma1 = max(x, 2) over rock: range [2, 9].
  CHECK(geometry.scalar_min == Approx(2.0));
  CHECK(geometry.scalar_max == Approx(9.0));
  CHECK(geometry.triangle_meshes[1].scalars.front() == Approx(5.5));
}

TEST_CASE("isosurface reports bad input as adit::Error", "[marching_cubes]") {
  SilentProgress progress;
  ParamValues params;
  CHECK_THROWS_AS(marching_cubes::IsosurfaceVisualizer().build(VisualInput{}, params, progress), Error);
  VisualInput input;
  input.grids.push_back(stressed_grid_with_opening(6));
  params.set("field", std::string("no_such_field"));
  CHECK_THROWS_WITH(marching_cubes::IsosurfaceVisualizer().build(input, params, progress),
                    Catch::Contains("no_such_field") && Catch::Contains("sigma1"));
  params.set("field", std::string("sxx"));
  params.set("values", std::string("1, two"));
  CHECK_THROWS_WITH(marching_cubes::IsosurfaceVisualizer().build(input, params, progress), Catch::Contains("two"));
}
