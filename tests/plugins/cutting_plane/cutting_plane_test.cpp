#include "cutting_plane_visualizer.h"

#include <adit/viz/stored_scalar.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>

using namespace adit;

namespace {

Grid3D grid_of(std::array<int, 3> dims, Vec3 origin, Vec3 spacing, const std::function<double(Vec3)>& f) {
  Grid3D g;
  g.name = "g";
  g.dims = dims;
  g.origin = origin;
  g.spacing = spacing;
  Field field{"value", FieldKind::Scalar, "MPa", {}};
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) field.values.push_back(f(g.point(i, j, k)));
  g.fields.set(field);
  return g;
}

// Textbook trilinear interpolation written independently of the plugin
// (thesis equations 4.3.2, weights per corner).
double reference_trilinear(const Grid3D& g, Vec3 p) {
  const double x = (p.x - g.origin.x) / g.spacing.x, y = (p.y - g.origin.y) / g.spacing.y,
               z = (p.z - g.origin.z) / g.spacing.z;
  const int i = std::min(static_cast<int>(std::floor(x)), g.dims[0] - 2);
  const int j = std::min(static_cast<int>(std::floor(y)), g.dims[1] - 2);
  const int k = std::min(static_cast<int>(std::floor(z)), g.dims[2] - 2);
  const double u = x - i, v = y - j, w = z - k;
  const auto& values = g.fields.find("value")->values;
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double weight = (di ? u : 1 - u) * (dj ? v : 1 - v) * (dk ? w : 1 - w);
    sum += weight * values[g.index(i + di, j + dj, k + dk)];
  }
  return sum;
}

double mesh_area(const RenderMesh& m) {
  double area = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 n = cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                         m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]);
    area += 0.5 * std::sqrt(dot(n, n));
  }
  return area;
}

RenderGeometry build(const Grid3D& g, const ParamValues& params) {
  VisualInput input;
  input.grids.push_back(g);
  SilentProgress progress;
  return cutting_plane::CuttingPlaneVisualizer().build(input, params, progress);
}

std::string exact(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

TEST_CASE("oblique plane values equal trilinear interpolation of the grid", "[cutting_plane]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-50, 50);
  for (Vec3 origin : {Vec3{0, 0, 0}, Vec3{4.2e5, 6.9e6, -800}}) {
    const Grid3D g = grid_of({9, 7, 6}, origin, {2, 3, 2.5}, [&](Vec3) { return noise(rng); });
    ParamValues params;
    params.set("field", std::string("value"));
    params.set("orientation", std::string("normal"));
    params.set("normal_x", 1.0);
    params.set("normal_y", 2.0);
    params.set("normal_z", 3.0);
    const Vec3 n = (1.0 / std::sqrt(14.0)) * Vec3{1, 2, 3};
    const Vec3 centre = origin + Vec3{8, 9, 6.25};
    params.set("positions", exact(dot(n, centre)));
    params.set("mode", std::string("smooth"));
    params.set("step", 0.7);
    const RenderGeometry geometry = build(g, params);
    REQUIRE(geometry.triangle_meshes.size() == 1);
    const RenderMesh& m = geometry.triangle_meshes[0];
    REQUIRE(m.indices.size() > 100);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      // On the plane (relative to the coordinates' size) ...
      REQUIRE(std::abs(dot(n, m.positions[v]) - dot(n, centre)) < 1e-9 * (1 + std::abs(dot(n, centre))));
      // ... and valued as the independent trilinear interpolation (float scalars: 1e-5 relative).
      REQUIRE(m.scalars[v] == Approx(reference_trilinear(g, m.positions[v])).margin(1e-4));
      REQUIRE(dot(m.normals[v], n) == Approx(1.0));
    }
  }
}

TEST_CASE("a plane through a cube's centre normal to its diagonal is the regular hexagon", "[cutting_plane]") {
  const double L = 10;
  const Grid3D g = grid_of({11, 11, 11}, {0, 0, 0}, {1, 1, 1}, [](Vec3 p) { return p.x; });
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("orientation", std::string("normal"));
  params.set("normal_x", 1.0);
  params.set("normal_y", 1.0);
  params.set("normal_z", 1.0);
  params.set("positions", exact(1.5 * L / std::sqrt(3.0)));
  params.set("step", 0.37);
  const RenderGeometry geometry = build(g, params);
  // Hexagon of side L / sqrt 2: area 3 sqrt(3) / 4 L^2; clipping is exact,
  // so only rounding separates them.
  CHECK(mesh_area(geometry.triangle_meshes[0]) == Approx(3 * std::sqrt(3.0) / 4 * L * L).epsilon(1e-9));
}

TEST_CASE("discrete bands: pieces keep the true values and lie within one band", "[cutting_plane]") {
  // A linear field is reproduced exactly by trilinear interpolation, so the
  // true value at every piece corner must lie inside the piece's band.
  auto f = [](Vec3 p) { return 3 * p.x - 2 * p.y + 0.5 * p.z; };
  const Grid3D g = grid_of({12, 10, 8}, {0, 0, 0}, {1, 1, 1}, f);
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("orientation", std::string("east-west"));
  params.set("positions", std::string("4.5"));
  params.set("count", 7LL);
  params.set("min", -10.0);
  params.set("max", 25.0);
  params.set("lines", true);
  const RenderGeometry geometry = build(g, params);
  const RenderMesh& m = geometry.triangle_meshes.at(0);
  REQUIRE(!m.indices.empty());
  CHECK(geometry.scalar_min == -10.0f);
  CHECK(geometry.scalar_max == 25.0f);
  const double width = 35.0 / 7;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    double mean = 0;
    for (int c = 0; c < 3; ++c) mean += m.scalars[m.indices[t + c]] / 3.0;
    const int band = std::clamp(static_cast<int>(std::floor((mean - -10.0) / width)), 0, 6);
    for (int c = 0; c < 3; ++c) {
      const Vec3 p = m.positions[m.indices[t + c]];
      REQUIRE(m.scalars[m.indices[t + c]] == Approx(f(p)).margin(1e-4));
      REQUIRE(p.y == Approx(4.5));
      const double lo = band == 0 ? -1e300 : -10.0 + band * width, hi = band == 6 ? 1e300 : lo + width;
      REQUIRE(f(p) >= (band == 0 ? lo : lo - 1e-9));
      REQUIRE(f(p) <= (band == 6 ? hi : -10.0 + (band + 1) * width + 1e-9));
    }
  }
  // The bands tile the plane: x in [0, 11], z in [0, 7].
  CHECK(mesh_area(m) == Approx(77.0).epsilon(1e-9));
  // Contour lines sit on their levels.
  REQUIRE(geometry.line_sets.size() == 1);
  const RenderMesh& lines = geometry.line_sets[0];
  REQUIRE(!lines.indices.empty());
  for (std::size_t v = 0; v < lines.positions.size(); ++v)
    REQUIRE(f(lines.positions[v]) == Approx(lines.scalars[v]).margin(1e-4));
}

TEST_CASE("openings are cut out of the plane and nearby values stay finite", "[cutting_plane]") {
  // A stress whose sxx = x + y: stresses are extrapolated linearly into the
  // opening (a scalar with nothing to derive from is not: grid_sampler.h).
  Grid3D g = grid_of({21, 21, 21}, {0, 0, 0}, {1, 1, 1}, [](Vec3 p) { return p.x + p.y; });
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * g.point_count(), 1.0)};
  for (std::size_t n = 0; n < g.point_count(); ++n) stress.values[6 * n] = g.fields.find("value")->values[n];
  g.fields.set(stress);
  g.mask.assign(g.point_count(), 0);
  auto& values = g.fields.find("stress")->values;
  const Vec3 c{10, 10, 10};
  const double R = 5.0;
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i) {
        const Vec3 d = g.point(i, j, k) - c;
        if (dot(d, d) < R * R) {
          g.mask[g.index(i, j, k)] = 1;
          values[6 * g.index(i, j, k)] = 1e9;  // garbage that must not leak
        }
      }
  ParamValues params;
  params.set("field", std::string("sxx"));
  params.set("positions", std::string("10"));
  params.set("mode", std::string("smooth"));
  const RenderGeometry geometry = build(g, params);
  const RenderMesh& m = geometry.triangle_meshes.at(0);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 d = m.positions[v] - c;
    // The cut follows the mask's 0.5 level, within a cell of the sphere.
    REQUIRE(std::sqrt(dot(d, d)) > R - 1.0);
    // Extrapolation reproduces the linear field right up to the wall.
    REQUIRE(m.scalars[v] == Approx(m.positions[v].x + m.positions[v].y).margin(1e-4));
  }
  const double area = mesh_area(m);
  CHECK(area < 400 - M_PI * (R - 1) * (R - 1));
  CHECK(area > 400 - M_PI * (R + 1) * (R + 1));
}

TEST_CASE("several planes at once, and planes missing the grid are empty", "[cutting_plane]") {
  const Grid3D g = grid_of({5, 5, 5}, {0, 0, 0}, {1, 1, 1}, [](Vec3 p) { return p.z; });
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("orientation", std::string("north-south"));
  params.set("positions", std::string("0, 1.5, 4, 9"));
  const RenderGeometry geometry = build(g, params);
  REQUIRE(geometry.triangle_meshes.size() == 4);
  for (int n = 0; n < 3; ++n) CHECK(mesh_area(geometry.triangle_meshes[n]) == Approx(16.0));
  CHECK(geometry.triangle_meshes[3].indices.empty());
  for (const Vec3& p : geometry.triangle_meshes[1].positions) REQUIRE(p.x == Approx(1.5));
}

TEST_CASE("cutting plane reports bad parameters as adit::Error", "[cutting_plane]") {
  const Grid3D g = grid_of({3, 3, 3}, {0, 0, 0}, {1, 1, 1}, [](Vec3 p) { return p.z; });
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("orientation", std::string("sideways"));
  CHECK_THROWS_WITH(build(g, params), Catch::Contains("sideways"));
  params.set("orientation", std::string("normal"));
  params.set("normal_z", 0.0);
  CHECK_THROWS_AS(build(g, params), Error);
  params.set("orientation", std::string("plan"));
  params.set("field", std::string("sigma1"));
  CHECK_THROWS_WITH(build(g, params), Catch::Contains("sigma1"));
  params.set("field", std::string("value"));
  params.set("step", 1e-6);
  CHECK_THROWS_WITH(build(g, params), Catch::Contains("step"));
}

TEST_CASE("sigma1 stored once per grid gives the same planes as sigma1 derived per sample", "[cutting_plane]") {
  // A tensor grid with an opening: the stored field (what the desktop's
  // layer builder keeps) must change nothing but the speed.
  Grid3D g = grid_of({14, 12, 10}, {3e5, 7e6, -500}, {2, 2, 2}, [](Vec3) { return 0.0; });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> stress(-5, 40);
  Field tensor{"stress", FieldKind::SymTensor, "MPa", {}};
  for (std::size_t n = 0; n < 6 * g.point_count(); ++n) tensor.values.push_back(stress(rng));
  g.fields.set(tensor);
  g.mask.assign(g.point_count(), 0);
  for (int k = 3; k < 6; ++k) g.mask[g.index(6, 5, k)] = g.mask[g.index(7, 5, k)] = 1;
  Grid3D stored = g;
  REQUIRE(viz::store_derived_scalar(stored.fields, "sigma1", stored.point_count()));
  for (const char* orientation : {"plan", "normal"}) {
    ParamValues params;
    params.set("field", std::string("sigma1"));
    params.set("orientation", std::string(orientation));
    params.set("normal_x", 0.4);
    params.set("normal_y", -1.0);
    params.set("normal_z", 0.7);
    params.set("lines", true);
    const RenderGeometry a = build(g, params), b = build(stored, params);
    REQUIRE(a.triangle_meshes.size() == 1);
    CHECK(a.scalar_name == b.scalar_name);
    CHECK(a.scalar_unit == b.scalar_unit);
    CHECK(a.scalar_min == b.scalar_min);
    CHECK(a.scalar_max == b.scalar_max);
    CHECK(a.triangle_meshes[0].positions == b.triangle_meshes[0].positions);
    CHECK(a.triangle_meshes[0].scalars == b.triangle_meshes[0].scalars);
    CHECK(a.triangle_meshes[0].indices == b.triangle_meshes[0].indices);
    CHECK(a.line_sets[0].positions == b.line_sets[0].positions);
    CHECK(a.triangle_meshes[0].indices.size() > 300);
  }
}
