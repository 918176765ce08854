#include "ribbon_visualizer.h"
#include "trajectory.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <sstream>

using namespace adit;
using namespace adit::trajectory_ribbons;

namespace {

Grid3D tensor_grid(std::array<int, 3> dims, Vec3 origin, double h, const std::function<viz::SymTensor(Vec3)>& f) {
  Grid3D g;
  g.name = "g";
  g.dims = dims;
  g.origin = origin;
  g.spacing = {h, h, h};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const auto t = f(g.point(i, j, k));
        stress.values.insert(stress.values.end(), t.begin(), t.end());
      }
  g.fields.set(stress);
  return g;
}

// a * u u^T + b * v v^T + c * w w^T for an orthonormal frame (u, v, w).
viz::SymTensor from_frame(double a, Vec3 u, double b, Vec3 v, double c, Vec3 w) {
  auto part = [&](double s, Vec3 e, int p, int q) {
    const double x[3] = {e.x, e.y, e.z};
    return s * x[p] * x[q];
  };
  viz::SymTensor t;
  const int pq[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
  for (int n = 0; n < 6; ++n)
    t[n] = part(a, u, pq[n][0], pq[n][1]) + part(b, v, pq[n][0], pq[n][1]) + part(c, w, pq[n][0], pq[n][1]);
  return t;
}

Vec3 unit(Vec3 v) { return (1.0 / std::sqrt(dot(v, v))) * v; }

}  // namespace

TEST_CASE("a uniform field gives straight ribbons along sigma1", "[ribbons]") {
  const Vec3 e1 = unit({1, 2, 2}), e2 = unit({2, -1, 0}), e3 = cross(e1, e2);
  const auto t = from_frame(30, e1, 20, e2, 10, e3);
  const Vec3 origin{5.1e5, 7.2e6, -900};
  VisualInput input;
  input.grids.push_back(tensor_grid({11, 11, 11}, origin, 2.0, [&](Vec3) { return t; }));
  ParamValues params;
  auto text = [](Vec3 p) {
    std::ostringstream out;
    out.precision(17);
    out << p.x << ", " << p.y << " " << p.z;
    return out.str();
  };
  params.set("start", text(origin + Vec3{4, 10, 10}));
  params.set("end", text(origin + Vec3{16, 10, 10}));
  params.set("count", 4LL);
  params.set("width", 0.5);
  SilentProgress progress;
  const RenderGeometry g = RibbonVisualizer().build(input, params, progress);
  REQUIRE(g.line_sets.size() == 1);
  const RenderMesh& lines = g.line_sets[0];
  REQUIRE(lines.indices.size() >= 4 * 2 * 5);
  for (std::size_t s = 0; s < lines.indices.size(); s += 2) {
    const Vec3 d = lines.positions[lines.indices[s + 1]] - lines.positions[lines.indices[s]];
    // Every segment along +-e1 (exact up to rounding at 1e6 m coordinates).
    REQUIRE(std::abs(dot(unit(d), e1)) > 1 - 1e-9);
  }
  for (float v : lines.scalars) REQUIRE(v == Approx(30));
  // Ribbon width along sigma2, normal along sigma3.
  const RenderMesh& ribbon = g.triangle_meshes.at(0);
  for (std::size_t v = 0; v + 1 < ribbon.positions.size(); v += 2) {
    const Vec3 across = ribbon.positions[v + 1] - ribbon.positions[v];
    REQUIRE(std::sqrt(dot(across, across)) == Approx(0.5));
    REQUIRE(std::abs(dot(unit(across), e2)) > 1 - 1e-6);
    REQUIRE(std::abs(dot(ribbon.normals[v], e3)) > 1 - 1e-9);
  }
  // Triangles face their vertex normals.
  for (std::size_t tri = 0; tri < ribbon.indices.size(); tri += 3) {
    const Vec3 a = ribbon.positions[ribbon.indices[tri]], b = ribbon.positions[ribbon.indices[tri + 1]],
               c = ribbon.positions[ribbon.indices[tri + 2]];
    REQUIRE(dot(cross(b - a, c - a), ribbon.normals[ribbon.indices[tri]]) > 0);
  }
  // Each ribbon runs to the grid's bounds: some end point touches a face.
  const double lo[3] = {origin.x, origin.y, origin.z};
  int on_bounds = 0;
  for (const Vec3& p : lines.positions) {
    const double x[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a)
      if (std::abs(x[a] - lo[a]) < 0.01 || std::abs(x[a] - lo[a] - 20) < 0.01) ++on_bounds;
  }
  CHECK(on_bounds >= 2 * 4 - 1);
}

TEST_CASE("principal axes rotating about an axis give circular trajectories", "[ribbons]") {
  // sigma1 = 10 along the tangent of circles about the z axis, sigma2 = 5
  // along z, sigma3 = 2 radial: the trajectories are those circles.
  const auto field = [](Vec3 p) {
    const double r = std::hypot(p.x, p.y);
    const Vec3 radial{p.x / r, p.y / r, 0}, tangent{-p.y / r, p.x / r, 0};
    return from_frame(10, tangent, 5, {0, 0, 1}, 2, radial);
  };
  const Grid3D g = tensor_grid({41, 41, 5}, {-10, -10, -1}, 0.5, field);
  const TensorSampler sampler(g, "stress");
  TrajectorySettings s;
  s.max_step = 0.5;
  s.initial_step = 0.25;
  s.tolerance = 1e-4;
  s.max_length = 0.9 * 2 * M_PI * 6;
  StopReason reason;
  const auto line = trace(sampler, {6, 0, 0}, {0, 1, 0}, s, &reason);
  CHECK(reason == StopReason::Length);
  REQUIRE(line.size() > 20);
  double length = 0;
  for (std::size_t n = 0; n < line.size(); ++n) {
    const Vec3 p = line[n].position;
    // Trilinear interpolation of the tensor bends the direction by O(h^2 /
    // r^2) ~ 1%, which accumulates to well under 0.5% of the radius here.
    REQUIRE(std::hypot(p.x, p.y) == Approx(6.0).epsilon(0.005));
    REQUIRE(std::abs(p.z) < 1e-9);
    REQUIRE(dot(line[n].principal.axes[0], unit({-p.y, p.x, 0})) > 0.999);
    if (n > 0) {
      const Vec3 d = p - line[n - 1].position;
      length += std::sqrt(dot(d, d));
    }
  }
  CHECK(length == Approx(s.max_length).epsilon(1e-6));
  // Having gone 0.9 of the way round it ends near angle 0.9 * 2 pi.
  const Vec3 last = line.back().position;
  CHECK(std::atan2(last.y, last.x) == Approx(0.9 * 2 * M_PI - 2 * M_PI).margin(0.02));
}

TEST_CASE("ribbons stop at hydrostatic points and at openings", "[ribbons]") {
  // Uniaxial along x for x < 5, hydrostatic beyond.
  Grid3D g = tensor_grid({11, 5, 5}, {0, 0, 0}, 1.0, [](Vec3 p) {
    return p.x < 5 ? viz::SymTensor{10, 1, 1, 0, 0, 0} : viz::SymTensor{4, 4, 4, 0, 0, 0};
  });
  TrajectorySettings s;
  s.max_step = 1;
  s.max_length = 100;
  StopReason reason;
  const auto line = trace(TensorSampler(g, "stress"), {1, 2, 2}, {1, 0, 0}, s, &reason);
  CHECK(reason == StopReason::Hydrostatic);
  // The interpolated tensor turns hydrostatic between x = 4 and 5.
  CHECK(line.back().position.x > 4.0);
  CHECK(line.back().position.x < 5.0);

  // Same uniaxial field everywhere, an opening over x >= 7.
  Grid3D open = tensor_grid({11, 5, 5}, {0, 0, 0}, 1.0, [](Vec3) { return viz::SymTensor{10, 1, 1, 0, 0, 0}; });
  open.mask.assign(open.point_count(), 0);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 7; i < 11; ++i) open.mask[open.index(i, j, k)] = 1;
  const auto blocked = trace(TensorSampler(open, "stress"), {1, 2, 2}, {1, 0, 0}, s, &reason);
  CHECK(reason == StopReason::Opening);
  // Rock fraction drops below 0.5 at x = 6.5.
  CHECK(blocked.back().position.x == Approx(6.5).margin(1e-3));
  // A hydrostatic seed gives nothing.
  VisualInput input;
  input.grids.push_back(tensor_grid({3, 3, 3}, {0, 0, 0}, 1.0, [](Vec3) { return viz::SymTensor{3, 3, 3, 0, 0, 0}; }));
  SilentProgress progress;
  const RenderGeometry none = RibbonVisualizer().build(input, ParamValues{}, progress);
  CHECK(none.triangle_meshes.at(0).indices.empty());
}

TEST_CASE("ribbons report bad input as adit::Error", "[ribbons]") {
  SilentProgress progress;
  CHECK_THROWS_AS(RibbonVisualizer().build(VisualInput{}, ParamValues{}, progress), Error);
  VisualInput input;
  input.grids.push_back(tensor_grid({3, 3, 3}, {0, 0, 0}, 1.0, [](Vec3) { return viz::SymTensor{3, 2, 1, 0, 0, 0}; }));
  ParamValues params;
  params.set("field", std::string("strain"));
  CHECK_THROWS_WITH(RibbonVisualizer().build(input, params, progress), Catch::Contains("strain") && Catch::Contains("stress"));
  params.set("field", std::string("stress"));
  params.set("width", -1.0);
  CHECK_THROWS_WITH(RibbonVisualizer().build(input, params, progress), Catch::Contains("width"));
  params.set("width", 0.0);
  params.set("start", std::string("1, 2"));
  CHECK_THROWS_WITH(RibbonVisualizer().build(input, params, progress), Catch::Contains("start"));
}

TEST_CASE("ribbons take the first grid with a volume and say why when every grid is flat", "[ribbons]") {
  SilentProgress progress;
  const auto uniform = [](Vec3) { return viz::SymTensor{30, 20, 10, 0, 0, 0}; };  // sigma1 along x
  Grid3D section = tensor_grid({9, 9, 1}, {0, 0, 0}, 1.0, uniform);
  section.name = "plan";
  section.spacing.z = 1.0;  // a flat axis's spacing, as the host gives it
  Grid3D volume = tensor_grid({9, 9, 9}, {0, 0, 0}, 1.0, uniform);
  volume.name = "box";

  VisualInput input;
  input.grids = {section, volume};
  ParamValues params;
  params.set("count", 3LL);
  const RenderGeometry drawn = RibbonVisualizer().build(input, params, progress);
  REQUIRE_FALSE(drawn.triangle_meshes.empty());
  double x_min = 1e9, x_max = -1e9, z_min = 1e9, z_max = -1e9;
  for (const RenderMesh& mesh : drawn.triangle_meshes)
    for (const Vec3 p : mesh.positions) {
      x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
      z_min = std::min(z_min, p.z), z_max = std::max(z_max, p.z);
    }
  // Straight along x through the box's mid height (the rake's default).
  CHECK(x_max - x_min > 7.0);
  CHECK(z_min > 3.0);
  CHECK(z_max < 5.0);

  input.grids = {section};
  CHECK_THROWS_WITH(RibbonVisualizer().build(input, params, progress),
                    Catch::Contains("every grid is flat") && Catch::Contains("'plan' (9 x 9 x 1 points)"));
  input.grids = {section, volume};
  params.set("grid", std::string("plan"));
  CHECK_THROWS_WITH(RibbonVisualizer().build(input, params, progress),
                    Catch::Contains("grid 'plan' is flat") && Catch::Contains("stress ribbons"));
}
