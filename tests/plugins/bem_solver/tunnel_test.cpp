// A long circular tunnel: at mid-length the wall and near-wall stresses
// approach the plane-strain Kirsch solution as the facets are refined.
#include "analytic_solutions.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace adit::bem::test {
namespace {

struct TunnelErrors {
  double wall = 0, near_wall = 0;
  std::size_t nodes = 0;
};

// Far field: S = 10 MPa compression across the tunnel (x), 5 MPa along it.
TunnelErrors tunnel_errors(int segments, const std::string& method) {
  const double a = 2.0, nu = 0.25, S = -10.0, szz = -5.0;
  // 6 diameters each side of the section: end effects there are far below
  // the discretisation error (checked with 10 diameters: same figures to 0.2%).
  const TriangleSurface tunnel = cylinder(a, -12 * a, 12 * a, segments);
  FieldStress field;
  field.stress = {-S, 0, -szz, 0, 0, 0};
  ParamValues params;
  params.set("method", method);
  const auto solution = run_solver({tunnel}, field, {20000.0, nu}, params);
  TunnelErrors e;
  e.nodes = solution->stats().nodes;
  const TriangleSurface wall = solution->wall_results()[0];
  const Field& stress = *wall.point_fields.find("stress");
  for (std::size_t v = 0; v < wall.vertices.size(); ++v) {
    const Vec3 p = wall.vertices[v];
    if (std::fabs(p.z) > 0.6 * a || std::hypot(p.x, p.y) < 0.99 * a) continue;  // mid-length ring only
    const Sym exact = kirsch_x(a, S, szz, nu, p);
    for (int c = 0; c < 4; ++c) e.wall = std::max(e.wall, std::fabs(-stress.values[6 * v + c] - exact[c]) / 10.0);
  }
  std::vector<Vec3> points;
  for (double r : {1.5 * a, 2.0 * a})
    for (int k = 0; k < 12; ++k) points.push_back({r * std::cos(0.26 * k + 0.1), r * std::sin(0.26 * k + 0.1), 0.0});
  SilentProgress progress;
  const auto results = solution->evaluate(points, progress);
  for (std::size_t p = 0; p < points.size(); ++p) {
    REQUIRE_FALSE(results[p].inside);
    const Sym exact = kirsch_x(a, S, szz, nu, points[p]);
    for (int c = 0; c < 4; ++c) e.near_wall = std::max(e.near_wall, std::fabs(-results[p].stress[c] - exact[c]) / 10.0);
  }
  std::printf("tunnel %-10s %2d segments (%4zu nodes): wall error %.4f, near-wall (1.5a, 2a) error %.4f of |S|\n",
              method.c_str(), segments, e.nodes, e.wall, e.near_wall);
  return e;
}

TEST_CASE("long tunnel approaches Kirsch at mid-length") {
  const std::string method = GENERATE(as<std::string>{}, "dense", "compressed");
  CAPTURE(method);
  const TunnelErrors coarse = tunnel_errors(12, method);
  const TunnelErrors fine = tunnel_errors(20, method);
  CHECK(fine.wall < coarse.wall);
  CHECK(fine.near_wall < coarse.near_wall);
  // The wall error is the O(h^2) bias of recovering nodal stress from
  // element averages on a coarse faceted circle: 47% of |S| with 12 facets,
  // 18% with 20 (ratio 2.6, close to (20/12)^2 = 2.8), i.e. 6% of the 3 S
  // hoop peak. At 1.5 a and 2 a the field is smooth: 2.2% with 20 facets.
  CHECK(fine.wall < 0.22);
  CHECK(fine.near_wall < 0.03);
}

}  // namespace
}  // namespace adit::bem::test
