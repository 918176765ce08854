// The exact cutting plane: clipped by the walls' own section (areas against
// the analytic section of a faceted tunnel), valued at its vertices, and
// refined until the values are linear across its triangles.
#include "exact_section.h"
#include "cutting_plane_visualizer.h"

#include "cylinder_surface.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::cutting_plane;

namespace {

const double kPi = std::acos(-1.0);

double section_area(const Section& s) {
  double area = 0;
  for (std::size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
    const Vec3 a = s.positions[s.triangles[t]], b = s.positions[s.triangles[t + 1]],
               c = s.positions[s.triangles[t + 2]];
    area += 0.5 * norm(cross(b - a, c - a));
  }
  return area;
}

// Distance from the y axis (the test tunnel's).
double radius(Vec3 p) {
  return std::hypot(p.x, p.z);
}

std::vector<double> linear_values(const std::vector<Vec3>& points) {
  std::vector<double> v;
  for (const Vec3& p : points) v.push_back(p.x + 2 * p.z);
  return v;
}

}  // namespace

TEST_CASE("exact plane normal to a tunnel: the square less the tunnel's polygon",
          "[cutting_plane][exact]") {
  const double r = 3;
  const int n = 32;
  const std::vector<TriangleSurface> walls{test::cylinder_surface(r, n, 20)};
  Section s;
  ExactSectionOptions options;
  options.max_edge = 2;
  const ExactSectionStats stats = cut_exact(walls, Plane{{0, 1, 0}, 0.0}, {-10, -10, -10},
                                            {10, 10, 10}, linear_values, options, s);
  // Each facet is two triangles, each cut once.
  CHECK(stats.wall_segments == static_cast<std::size_t>(2 * n));
  // The faceted wall is cut exactly: only rounding separates the areas...
  CHECK(section_area(s) == Approx(400 - test::regular_polygon_area(r, n)).epsilon(1e-12));
  // ...and the circle's section differs from it by the chord error alone.
  const double chord_error = kPi * r * r - test::regular_polygon_area(r, n);
  CHECK(std::abs(section_area(s) - (400 - kPi * r * r)) <= chord_error * (1 + 1e-9));
  // Every vertex is rock: none strictly inside the polygon's inscribed circle.
  std::size_t on_wall = 0;
  for (const Vec3& p : s.positions) {
    REQUIRE(radius(p) >= r * std::cos(kPi / n) * (1 - 1e-12));
    if (radius(p) <= r * (1 + 1e-12)) ++on_wall;
    REQUIRE(std::abs(p.y) < 1e-12);
  }
  CHECK(on_wall >= static_cast<std::size_t>(n));
  // Values are the function's own at the vertices.
  const std::vector<double> expected = linear_values(s.positions);
  for (std::size_t v = 0; v < s.positions.size(); ++v)
    REQUIRE(s.values[v] == Approx(expected[v]).margin(1e-12));
}

TEST_CASE("exact plane oblique to a tunnel: both areas grow by 1 / cos of the tilt",
          "[cutting_plane][exact]") {
  const double r = 3, tilt = 30 * kPi / 180;
  const int n = 48;
  const std::vector<TriangleSurface> walls{test::cylinder_surface(r, n, 40)};
  Section s;
  ExactSectionOptions options;
  options.max_edge = 1.5;
  const Vec3 normal{0, std::cos(tilt), std::sin(tilt)};
  cut_exact(walls, Plane{normal, 0.0}, {-10, -10, -10}, {10, 10, 10}, linear_values, options, s);
  // The box's section is 20 by 20 / cos(tilt); the tunnel's an elongated polygon.
  CHECK(section_area(s) ==
        Approx((400 - test::regular_polygon_area(r, n)) / std::cos(tilt)).epsilon(1e-12));
  for (const Vec3& p : s.positions) REQUIRE(std::abs(dot(p, normal)) < 1e-12);
}

TEST_CASE("exact plane through two tunnels and one leaving the box", "[cutting_plane][exact]") {
  const double r = 2;
  const int n = 24;
  // One tunnel in the box; one whose section crosses the box's edge, so the
  // plane keeps only what is in the box and outside both.
  const std::vector<TriangleSurface> walls{
      test::cylinder_surface(r, n, 20, 1, {-4, 0, 0}, "west"),
      test::cylinder_surface(r, n, 20, 1, {10, 0, 0}, "east edge")};
  Section s;
  ExactSectionOptions options;
  options.max_edge = 1;
  cut_exact(walls, Plane{{0, 1, 0}, 0.0}, {-10, -10, -10}, {10, 10, 10}, linear_values, options, s);
  // The east tunnel's polygon is symmetric about x = 10 (corners at angle 0 and pi).
  CHECK(section_area(s) == Approx(400 - 1.5 * test::regular_polygon_area(r, n)).epsilon(1e-12));
}

TEST_CASE("refinement near a wall: values linear across triangles within the tolerance",
          "[cutting_plane][exact]") {
  // Kirsch-like decay r^2 / rho^2: steep at the wall, flat far away.
  const double r = 3;
  const int n = 64;
  const std::vector<TriangleSurface> walls{test::cylinder_surface(r, n, 20)};
  auto kirsch = [&](Vec3 p) { return 10 + 30 * r * r / (p.x * p.x + p.z * p.z); };
  std::size_t calls = 0;
  const PointValues values = [&](const std::vector<Vec3>& points) {
    ++calls;
    std::vector<double> v;
    for (const Vec3& p : points) v.push_back(kirsch(p));
    return v;
  };
  // Worst interpolation error at triangle centroids, against the function.
  auto worst_error = [&](const Section& s) {
    double worst = 0;
    for (std::size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
      const Vec3 a = s.positions[s.triangles[t]], b = s.positions[s.triangles[t + 1]],
                 c = s.positions[s.triangles[t + 2]];
      const double linear =
          (s.values[s.triangles[t]] + s.values[s.triangles[t + 1]] + s.values[s.triangles[t + 2]]) /
          3;
      worst = std::max(worst, std::abs(linear - kirsch((1.0 / 3) * (a + b + c))));
    }
    return worst;
  };
  ExactSectionOptions coarse;
  coarse.max_edge = 2;
  coarse.max_rounds = 0;
  Section unrefined, refined;
  cut_exact(walls, Plane{{0, 1, 0}, 0.0}, {-15, -15, -15}, {15, 15, 15}, values, coarse, unrefined);
  ExactSectionOptions fine = coarse;
  fine.max_rounds = 12;
  fine.tolerance = 0.005;
  fine.min_edge = 0.005;
  fine.near_wall = 30;  // everywhere in the box: the bound below is over the whole plane
  const ExactSectionStats stats =
      cut_exact(walls, Plane{{0, 1, 0}, 0.0}, {-15, -15, -15}, {15, 15, 15}, values, fine, refined);
  const double range =
      30.0 * (1 - r * r / (2 * 15.0 * 15.0));  // wall 40, box corner 10 + 30 r^2 / 450
  INFO("refined " << stats.refined << " in " << stats.rounds << " rounds; unrefined error "
                  << worst_error(unrefined) << ", refined " << worst_error(refined));
  CHECK(stats.refined > 0);
  CHECK(stats.largest_change <= fine.tolerance * range * 1.001);
  // Centroid errors are of the order of the midpoint changes the refinement bounds.
  CHECK(worst_error(refined) <= 2 * fine.tolerance * range);
  CHECK(worst_error(unrefined) > 4 * worst_error(refined));
  // Refinement went to the wall, where the gradient is: most new vertices
  // lie within 2 radii of the axis.
  std::size_t near = 0, added = refined.positions.size() - unrefined.positions.size();
  for (const Vec3& p : refined.positions) near += radius(p) < 2 * r;
  std::size_t near_before = 0;
  for (const Vec3& p : unrefined.positions) near_before += radius(p) < 2 * r;
  CHECK(near - near_before > added / 2);
  // The area does not change with refinement.
  CHECK(section_area(refined) == Approx(section_area(unrefined)).epsilon(1e-12));
}

TEST_CASE("exact plane: a wall that is not closed is refused by name, a missed box gives nothing",
          "[cutting_plane][exact]") {
  TriangleSurface open = test::cylinder_surface(3, 16, 20, 1, {}, "open tube");
  open.triangles.resize(open.triangles.size() - 4);  // a facet and its caps' fans lose triangles
  Section s;
  CHECK_THROWS_WITH(
      cut_exact({open}, Plane{{0, 1, 0}, 0.0}, {-10, -10, -10}, {10, 10, 10}, linear_values, {}, s),
      Catch::Contains("open tube") && Catch::Contains("not a closed surface"));
  cut_exact({test::cylinder_surface(3, 16, 20)}, Plane{{0, 1, 0}, 11.0}, {-10, -10, -10},
            {10, 10, 10}, linear_values, {}, s);
  CHECK(s.triangles.empty());
}

namespace {

// A solution with a known field: sigma1 = 30 + x (sxx), rock outside the
// faceted y-axis tunnel of radius r, n facets (inside: within the
// polygon's inscribed circle, all that a plane of it asks about).
class TunnelSolution : public Solution {
 public:
  TunnelSolution(double r, int n) : r_(r * std::cos(kPi / n)) {}
  void set_field_stress(const FieldStress&) override {}
  std::vector<TriangleSurface> wall_results() const override { return {}; }
  std::vector<PointResult> evaluate(const std::vector<Vec3>& points, Progress&) const override {
    std::vector<PointResult> out(points.size());
    for (std::size_t n = 0; n < points.size(); ++n) {
      out[n].inside = radius(points[n]) < r_ * (1 - 1e-9);
      if (!out[n].inside) out[n].stress = {30 + points[n].x, 5, 2, 0, 0, 0};
    }
    ++calls;
    return out;
  }
  SolveStats stats() const override { return {}; }
  mutable int calls = 0;

 private:
  double r_;
};

double mesh_area(const RenderMesh& m) {
  double area = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    area += 0.5 * norm(cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                             m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
  return area;
}

// A coarse grid of the same field (zero in the tunnel, masked), the walls
// with a stress field, as a solve's results would be.
VisualInput tunnel_results(double r, int n) {
  VisualInput input;
  Grid3D g;
  g.name = "volume";
  g.dims = {11, 11, 11};
  g.origin = {-10, -10, -10};
  g.spacing = {2, 2, 2};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  Field sf{"strength_factor", FieldKind::Scalar, "", {}};
  for (int k = 0; k < 11; ++k)
    for (int j = 0; j < 11; ++j)
      for (int i = 0; i < 11; ++i) {
        const Vec3 p = g.point(i, j, k);
        const bool inside = radius(p) < r;
        g.mask.push_back(inside);
        for (double c : {inside ? 0 : 30 + p.x, inside ? 0 : 5.0, inside ? 0 : 2.0, 0.0, 0.0, 0.0})
          stress.values.push_back(c);
        sf.values.push_back(1.5);
      }
  g.fields.set(stress);
  g.fields.set(sf);
  input.grids.push_back(g);
  TriangleSurface wall = test::cylinder_surface(r, n, 20);
  // The walls carry the same field at their vertices, as a solve's do.
  Field wall_stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (const Vec3& p : wall.vertices)
    wall_stress.values.insert(wall_stress.values.end(), {30 + p.x, 5, 2, 0, 0, 0});
  wall.point_fields.set(wall_stress);
  input.surfaces.push_back(wall);
  // A surface without stresses (an imported fault, say) is not a wall.
  TriangleSurface fault;
  fault.name = "fault";
  fault.vertices = {{-10, -10, 5}, {10, -10, 5}, {0, 10, 5}};
  fault.triangles = {{0, 1, 2}};
  input.surfaces.push_back(fault);
  return input;
}

ParamValues plane_params(const std::string& evaluation, const std::string& field = "sigma1") {
  ParamValues p;
  p.set("field", field);
  p.set("orientation", std::string("east-west"));
  p.set("positions", std::string("0"));
  p.set("evaluation", evaluation);
  return p;
}

}  // namespace

TEST_CASE("cutting plane visualizer: direct with the solution, grid without",
          "[cutting_plane][exact]") {
  const double r = 3;
  const int n = 32;
  const VisualInput input = tunnel_results(r, n);
  const TunnelSolution solution(r, n);
  const CuttingPlaneVisualizer visualizer;
  const FieldVisualizer& field_visualizer = visualizer;
  SilentProgress progress;

  const RenderGeometry direct =
      field_visualizer.build(input, solution, plane_params("auto"), progress);
  REQUIRE(direct.triangle_meshes.size() == 1);
  CHECK(mesh_area(direct.triangle_meshes[0]) ==
        Approx(400 - test::regular_polygon_area(r, n)).epsilon(1e-9));
  CHECK(solution.calls > 0);
  // sigma1 = 30 + x at every vertex, the wall's included: the solution's own values.
  const RenderMesh& m = direct.triangle_meshes[0];
  std::size_t on_wall = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    REQUIRE(m.scalars[v] == Approx(30 + m.positions[v].x).margin(1e-4));
    on_wall += radius(m.positions[v]) <= r * (1 + 1e-9);
  }
  CHECK(on_wall >= static_cast<std::size_t>(n));

  // Without the solution (and with evaluation=grid) the plane is the grid's:
  // its hole follows the grid's cells, not the wall.
  for (const RenderGeometry& grid :
       {visualizer.build(input, plane_params("auto"), progress),
        field_visualizer.build(input, solution, plane_params("grid"), progress)}) {
    REQUIRE(grid.triangle_meshes.size() == 1);
    CHECK(std::abs(mesh_area(grid.triangle_meshes[0]) - (400 - test::regular_polygon_area(r, n))) >
          1.0);
  }
  // A field the solution cannot give: auto uses the grid, direct says why not.
  const int calls = solution.calls;
  CHECK_FALSE(
      field_visualizer.build(input, solution, plane_params("auto", "strength_factor"), progress)
          .triangle_meshes.empty());
  CHECK(solution.calls == calls);
  CHECK_THROWS_WITH(
      field_visualizer.build(input, solution, plane_params("direct", "strength_factor"), progress),
      Catch::Contains("strength_factor") && Catch::Contains("evaluation=grid"));
  CHECK_THROWS_WITH(visualizer.build(input, plane_params("direct"), progress),
                    Catch::Contains("needs the solution"));
}
