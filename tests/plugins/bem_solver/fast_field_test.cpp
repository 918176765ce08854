// The fast (clustered, low-rank far field) evaluation of stresses at many
// points against the direct sums over every element, including points in
// the near-wall blend zone and inside the opening.
#include "analytic_solutions.h"
#include "chebyshev_box.h"
#include "point_source.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace adit::bem::test {
namespace {

constexpr double kRadius = 5.0, kE = 40000.0, kNu = 0.25;

TEST_CASE("Chebyshev interpolation on a box is exact for polynomials of degree p - 1 per axis") {
  Box box;
  box.add(Vec3{1e6 - 2.0, 3.0, -1.0});
  box.add(Vec3{1e6 + 1.0, 4.5, 7.0});
  for (int p : {2, 3, 5}) {
    const ChebyshevBox cheb(box, p);
    auto f = [&](Vec3 x) {
      const double u = x.x - 1e6, v = x.y - 3.7, w = x.z - 2.0;
      return std::pow(u, p - 1) * std::pow(v, p - 1) * std::pow(w, p - 1) + 2.0 * u - v + 0.5;
    };
    std::vector<double> weights(cheb.node_count());
    std::mt19937 gen(p);
    std::uniform_real_distribution<double> t(0, 1);
    double worst = 0, scale = 0;
    for (int k = 0; k < 50; ++k) {
      const Vec3 x{box.lo.x + 3.0 * t(gen), box.lo.y + 1.5 * t(gen), box.lo.z + 8.0 * t(gen)};
      cheb.weights(x, weights.data());
      double interpolated = 0;
      for (int m = 0; m < cheb.node_count(); ++m) interpolated += weights[m] * f(cheb.node(m));
      worst = std::max(worst, std::fabs(interpolated - f(x)));
      scale = std::max(scale, std::fabs(f(x)));
    }
    CAPTURE(p);
    CHECK(worst <= 1e-9 * scale);
  }
  // A flat box (points in one plane) still interpolates within its plane.
  Box flat;
  flat.add(Vec3{0, 0, 2});
  flat.add(Vec3{4, 4, 2});
  const ChebyshevBox cheb(flat, 4);
  std::vector<double> weights(cheb.node_count());
  cheb.weights({1.0, 3.0, 2.0}, weights.data());
  double sum = 0, x = 0;
  for (int m = 0; m < cheb.node_count(); ++m) sum += weights[m], x += weights[m] * cheb.node(m).x;
  CHECK(sum == Approx(1.0).epsilon(1e-12));
  CHECK(x == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("an element's point source gives its one-point far field, and sources add") {
  const ElasticConstants elastic(kE, kNu);
  FarElement f;
  f.centroid = {1.0, 2.0, -0.5};
  f.normal = normalized(Vec3{0.3, -0.4, 0.866});
  f.area = 0.7;
  f.size_squared = 1.0;
  f.area_traction = {0.2, -1.1, 0.4};
  f.area_displacement = {1e-3, 4e-4, -2e-3};
  const Vec3 x{12.0, -7.0, 5.0};
  RawEvaluation by_element, by_source, twice;
  add_far(elastic, f, x, by_element);
  const PointSource s = point_source(f);
  add_point_source(elastic, s.strength, s.position, x, by_source);
  PointSource doubled;
  doubled.position = s.position;
  doubled.add_scaled(s, 2.0);
  add_point_source(elastic, doubled.strength, doubled.position, x, twice);
  for (int c = 0; c < 6; ++c) {
    CHECK(by_source.stress[c] == Approx(by_element.stress[c]).epsilon(1e-12));
    CHECK(twice.stress[c] == Approx(2 * by_element.stress[c]).epsilon(1e-12));
  }
  CHECK(norm(by_source.displacement - by_element.displacement) <=
        1e-12 * norm(by_element.displacement));
  CHECK(by_source.winding == Approx(by_element.winding).epsilon(1e-12));
}

TEST_CASE("fast field evaluation agrees with the direct sums, near the wall too") {
  const Sym far = {0, 0, -10, 0, 0, 0};
  const double tolerance = 1e-5;
  auto solve_with = [&](const std::string& evaluation, long long threads = 0) {
    ParamValues p;
    p.set("method", std::string("lu"));
    p.set("field_evaluation", evaluation);
    p.set("tolerance", tolerance);
    if (threads > 0) p.set("threads", threads);
    return run_solver({icosphere(kRadius, 3), icosphere(2.0, 2, {9.0, 0, 0})},
                      constant_field_from_tension(far), {kE, kNu}, p);
  };
  const auto direct = solve_with("direct"), fast = solve_with("fast");
  const auto fast_one = solve_with("fast", 1), fast_two = solve_with("fast", 2);
  std::vector<Vec3> points;
  const int side = 18;
  for (int k = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
        points.push_back({-8.0 + 19.0 * i / (side - 1), -8.0 + 16.0 * j / (side - 1),
                          -8.0 + 16.0 * k / (side - 1)});
  for (const Vec3& p : shell_points(1.02 * kRadius, 200))
    points.push_back(p);  // inside the blend zone
  SilentProgress progress;
  auto t0 = std::chrono::steady_clock::now();
  const auto rd = direct->evaluate(points, progress);
  const double direct_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  const auto rf = fast->evaluate(points, progress);
  const double fast_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu points x %zu elements: direct %.2f s, fast %.2f s\n", points.size(),
              direct->stats().elements, direct_s, fast_s);
  // Deterministic for a fixed thread count, and the same for one or two.
  const auto r1 = fast_one->evaluate(points, progress), r2 = fast_two->evaluate(points, progress);
  for (std::size_t p = 0; p < points.size(); ++p) {
    REQUIRE(r1[p].inside == r2[p].inside);
    CHECK(r1[p].stress == r2[p].stress);
  }
  double worst = 0, worst_u = 0, u_scale = 0, worst_exact = 0;
  std::size_t inside = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    REQUIRE(rd[p].inside == rf[p].inside);
    if (rd[p].inside) {
      ++inside;
      continue;
    }
    for (int c = 0; c < 6; ++c)
      worst = std::max(worst, std::fabs(rd[p].stress[c] - rf[p].stress[c]) / 10.0);
    worst_u = std::max(worst_u, norm(rd[p].displacement - rf[p].displacement));
    u_scale = std::max(u_scale, norm(rd[p].displacement));
    if (norm(points[p]) > 1.2 * kRadius && norm(points[p] - Vec3{9.0, 0, 0}) > 12.0) {
      const ElasticField ref = sphere_general(kRadius, far, kE, kNu, points[p]);
      for (int c = 0; c < 6; ++c)
        worst_exact = std::max(worst_exact, std::fabs(-rf[p].stress[c] - ref.stress[c]) / 10.0);
    }
  }
  std::printf(
      "fast vs direct field at %zu points (%zu inside): stress %.2e of the far field, displacement "
      "%.2e; "
      "fast vs analytic away from both openings %.4f\n",
      points.size(), inside, worst, worst_u / u_scale, worst_exact);
  CHECK(inside > 100);
  // Far pairs use the direct sums' own one-point rule, so what differs is
  // the Chebyshev interpolation alone: within ten times the tolerance.
  CHECK(worst < 10 * tolerance);
  CHECK(worst_u < 10 * tolerance * u_scale);
  // Beyond 12 m the small sphere changes the field by (2/12)^3 ~ 0.5%.
  CHECK(worst_exact < 0.03);
}

}  // namespace
}  // namespace adit::bem::test
