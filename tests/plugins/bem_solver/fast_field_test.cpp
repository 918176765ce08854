// The fast (clustered, low-rank far field) evaluation of stresses at many
// points against the direct sums over every element, including points in
// the near-wall blend zone and inside the opening.
#include "analytic_solutions.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace adit::bem::test {
namespace {

constexpr double kRadius = 5.0, kE = 40000.0, kNu = 0.25;

TEST_CASE("fast field evaluation agrees with the direct sums, near the wall too") {
  const Sym far = {0, 0, -10, 0, 0, 0};
  auto solve_with = [&](const std::string& evaluation) {
    ParamValues p;
    p.set("method", std::string("lu"));
    p.set("field_evaluation", evaluation);
    return run_solver({icosphere(kRadius, 3), icosphere(2.0, 2, {9.0, 0, 0})}, constant_field_from_tension(far),
                      {kE, kNu}, p);
  };
  const auto direct = solve_with("direct"), fast = solve_with("fast");
  std::vector<Vec3> points;
  const int side = 18;
  for (int k = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
        points.push_back({-8.0 + 19.0 * i / (side - 1), -8.0 + 16.0 * j / (side - 1), -8.0 + 16.0 * k / (side - 1)});
  for (const Vec3& p : shell_points(1.02 * kRadius, 200)) points.push_back(p);  // inside the blend zone
  SilentProgress progress;
  const auto rd = direct->evaluate(points, progress), rf = fast->evaluate(points, progress);
  double worst = 0, worst_u = 0, u_scale = 0, worst_exact = 0;
  std::size_t inside = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    REQUIRE(rd[p].inside == rf[p].inside);
    if (rd[p].inside) {
      ++inside;
      continue;
    }
    for (int c = 0; c < 6; ++c) worst = std::max(worst, std::fabs(rd[p].stress[c] - rf[p].stress[c]) / 10.0);
    worst_u = std::max(worst_u, norm(rd[p].displacement - rf[p].displacement));
    u_scale = std::max(u_scale, norm(rd[p].displacement));
    if (norm(points[p]) > 1.2 * kRadius && norm(points[p] - Vec3{9.0, 0, 0}) > 12.0) {
      const ElasticField ref = sphere_general(kRadius, far, kE, kNu, points[p]);
      for (int c = 0; c < 6; ++c) worst_exact = std::max(worst_exact, std::fabs(-rf[p].stress[c] - ref.stress[c]) / 10.0);
    }
  }
  std::printf("fast vs direct field at %zu points (%zu inside): stress %.2e of the far field, displacement %.2e; "
              "fast vs analytic away from both openings %.4f\n",
              points.size(), inside, worst, worst_u / u_scale, worst_exact);
  CHECK(inside > 100);
  // The far blocks use the 3-point rule where the direct sums may use one
  // point: the difference (1.5e-4 here) is that rule's error, far below the
  // 1% the discretisation leaves.
  CHECK(worst < 3e-4);
  CHECK(worst_u < 3e-4 * u_scale);
  // Beyond 12 m the small sphere changes the field by (2/12)^3 ~ 0.5%.
  CHECK(worst_exact < 0.03);
}

}  // namespace
}  // namespace adit::bem::test
