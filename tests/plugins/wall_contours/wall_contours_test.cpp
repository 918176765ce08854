#include "wall_contours_visualizer.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

// An n x n patch of the tilted plane z = 0.5 x + 1e6 (mine coordinates),
// two triangles per square.
TriangleSurface tilted_patch(int n, double size) {
  TriangleSurface s;
  s.name = "drift";
  s.layer = "stope";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = size * i / n, y = size * j / n;
      s.vertices.push_back({x, y, 0.5 * x + 1e6});
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

double value_at(Vec3 p) { return p.x + 2 * p.y; }

double area(const RenderMesh& m) {
  double a = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 n = cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                         m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
    a += 0.5 * std::sqrt(dot(n, n));
  }
  return a;
}

RenderGeometry build(const TriangleSurface& s, const ParamValues& params) {
  VisualInput input;
  input.surfaces.push_back(s);
  SilentProgress progress;
  return wall_contours::WallContoursVisualizer().build(input, params, progress);
}

TriangleSurface with_linear_point_field(TriangleSurface s) {
  Field f{"value", FieldKind::Scalar, "MPa", {}};
  for (const Vec3& v : s.vertices) f.values.push_back(value_at(v));
  s.point_fields.set(f);
  return s;
}

}  // namespace

TEST_CASE("filled bands split triangles exactly at the contour levels", "[wall_contours]") {
  const TriangleSurface s = with_linear_point_field(tilted_patch(6, 12.0));
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("count", 9LL);
  params.set("lines", true);
  const RenderGeometry g = build(s, params);
  REQUIRE(g.triangle_meshes.size() == 1);
  // Auto range: the field spans [0, 36] over the patch.
  CHECK(g.scalar_min == 0.0f);
  CHECK(g.scalar_max == 36.0f);
  CHECK(g.scalar_unit == "MPa");
  const RenderMesh& m = g.triangle_meshes[0];
  REQUIRE(m.normals.size() == m.positions.size());
  const double width = 4.0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    double mean = 0;
    for (int c = 0; c < 3; ++c) mean += m.scalars[m.indices[t + c]] / 3.0;
    const int band = static_cast<int>(std::floor(mean / width));
    for (int c = 0; c < 3; ++c) {
      const Vec3 p = m.positions[m.indices[t + c]];
      // The true value at each corner (float), not the band's middle.
      REQUIRE(m.scalars[m.indices[t + c]] == Approx(value_at(p)).margin(1e-5));
      // The field is linear on each triangle: piece corners lie in the band.
      REQUIRE(value_at(p) >= band * width - 1e-9);
      REQUIRE(value_at(p) <= (band + 1) * width + 1e-9);
      REQUIRE(p.z == Approx(0.5 * p.x + 1e6));
      // Normal of the plane z = 0.5 x, right-hand with the patch's winding.
      REQUIRE(dot(m.normals[m.indices[t + c]], Vec3{-0.5, 0, 1}) == Approx(std::sqrt(1.25)));
    }
  }
  // The pieces tile the patch: 12 x 12 stretched by the slope.
  CHECK(area(m) == Approx(144 * std::sqrt(1.25)).epsilon(1e-9));
  const RenderMesh& lines = g.line_sets.at(0);
  REQUIRE(!lines.indices.empty());
  for (std::size_t v = 0; v < lines.positions.size(); ++v)
    REQUIRE(value_at(lines.positions[v]) == Approx(lines.scalars[v]).margin(1e-9));
}

TEST_CASE("smooth mode keeps the surface and its vertex values", "[wall_contours]") {
  const TriangleSurface s = with_linear_point_field(tilted_patch(3, 3.0));
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("mode", std::string("smooth"));
  const RenderGeometry g = build(s, params);
  const RenderMesh& m = g.triangle_meshes.at(0);
  REQUIRE(m.positions.size() == s.vertices.size());
  REQUIRE(m.indices.size() == 3 * s.triangles.size());
  for (std::size_t v = 0; v < m.positions.size(); ++v) REQUIRE(m.scalars[v] == Approx(value_at(s.vertices[v])));
}

TEST_CASE("wall contours read principal stresses and cell fields", "[wall_contours]") {
  TriangleSurface s = tilted_patch(2, 2.0);
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (std::size_t v = 0; v < s.vertices.size(); ++v) stress.values.insert(stress.values.end(), {3, 1, 2, 0, 0, 0});
  s.point_fields.set(stress);
  Field factor{"strength_factor", FieldKind::Scalar, "", std::vector<double>(s.triangles.size(), 1.75)};
  s.cell_fields.set(factor);
  ParamValues params;
  params.set("mode", std::string("smooth"));
  for (auto [name, expected] : {std::pair<const char*, double>{"sigma1", 3}, {"sigma3", 1}, {"max_shear", 1},
                                {"mean_stress", 2}, {"strength_factor", 1.75}}) {
    params.set("field", std::string(name));
    const RenderGeometry g = build(s, params);
    INFO(name);
    for (float v : g.triangle_meshes.at(0).scalars) REQUIRE(v == Approx(expected));
  }
}

TEST_CASE("wall contours report bad input as adit::Error", "[wall_contours]") {
  SilentProgress progress;
  ParamValues params;
  CHECK_THROWS_WITH(wall_contours::WallContoursVisualizer().build(VisualInput{}, params, progress),
                    Catch::Contains("surface"));
  TriangleSurface s = with_linear_point_field(tilted_patch(1, 1.0));
  params.set("field", std::string("nope"));
  CHECK_THROWS_WITH(build(s, params), Catch::Contains("nope") && Catch::Contains("drift"));
  params.set("field", std::string("value"));
  params.set("surface", std::string("other"));
  CHECK_THROWS_WITH(build(s, params), Catch::Contains("other"));
  params.set("surface", std::string("stope"));
  CHECK_NOTHROW(build(s, params));
  s.triangles.push_back({0, 1, 99});
  CHECK_THROWS_WITH(build(s, params), Catch::Contains("99"));
}
