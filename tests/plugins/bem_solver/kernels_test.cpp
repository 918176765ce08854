// The quadrature rules and the Somigliana identities on their own: a Kelvin
// point-force field from a source inside a closed surface is an exact
// exterior elastic field, so the identities must reproduce it outside.
#include "boundary_mesh.h"
#include "field_evaluator.h"
#include "test_meshes.h"
#include "triangle_quadrature.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

namespace adit::bem {
namespace {

double integrate_monomial(const std::vector<TrianglePoint>& rule, int p, int q) {
  double s = 0;  // over the reference triangle (0,0),(1,0),(0,1), area 1/2
  for (const TrianglePoint& t : rule) s += t.weight * 0.5 * std::pow(t.bary[1], p) * std::pow(t.bary[2], q);
  return s;
}

double exact_monomial(int p, int q) {  // p! q! / (p + q + 2)!
  auto fact = [](int n) { double f = 1; for (int k = 2; k <= n; ++k) f *= k; return f; };
  return fact(p) * fact(q) / fact(p + q + 2);
}

TEST_CASE("triangle rules integrate polynomials of their degree exactly") {
  const struct { const std::vector<TrianglePoint>* rule; int degree; } rules[] = {
      {&triangle_rule_1(), 1}, {&triangle_rule_3(), 2}, {&triangle_rule_7(), 5}};
  for (const auto& r : rules)
    for (int p = 0; p <= r.degree; ++p)
      for (int q = 0; p + q <= r.degree; ++q)
        CHECK(integrate_monomial(*r.rule, p, q) == Approx(exact_monomial(p, q)).epsilon(1e-13));
  const std::vector<TrianglePoint> duffy = duffy_rule(6);
  for (int p = 0; p <= 4; ++p)
    for (int q = 0; p + q <= 4; ++q) CHECK(integrate_monomial(duffy, p, q) == Approx(exact_monomial(p, q)).epsilon(1e-12));
}

TEST_CASE("Duffy map integrates the 1/r singularity at a vertex") {
  // int over the right triangle (0,0),(1,0),(0,1) of 1/r from the origin
  // = int_0^{pi/2} dtheta / (cos + sin) = sqrt(2) asinh(1).
  const std::vector<TrianglePoint> duffy = duffy_rule(8);
  double s = 0;
  for (const TrianglePoint& t : duffy) s += t.weight * 0.5 / std::hypot(t.bary[1], t.bary[2]);
  // After the map the integrand is smooth but not polynomial in v: 8 points give ~3e-7.
  CHECK(s == Approx(std::sqrt(2.0) * std::asinh(1.0)).epsilon(1e-6));
}

// Kelvin displacement of a unit point force F at s, and its stress from a
// central-difference gradient and Hooke's law (independent of the D, S kernels).
struct PointForceField {
  ElasticConstants c;
  Vec3 s, F;
  Vec3 u(Vec3 x) const {
    const Vec3 r = x - s;
    const double R = norm(r);
    const double k = 1.0 / (16.0 * 3.14159265358979323846 * c.mu * (1 - c.nu) * R);
    return k * ((3 - 4 * c.nu) * F + (dot(r, F) / (R * R)) * r);
  }
  std::array<double, 6> stress(Vec3 x) const {
    const double h = 1e-5;
    double g[3][3];
    for (int j = 0; j < 3; ++j) {
      Vec3 d{j == 0 ? h : 0, j == 1 ? h : 0, j == 2 ? h : 0};
      const Vec3 up = u(x + d), um = u(x - d);
      g[0][j] = (up.x - um.x) / (2 * h);
      g[1][j] = (up.y - um.y) / (2 * h);
      g[2][j] = (up.z - um.z) / (2 * h);
    }
    const double lambda = 2 * c.mu * c.nu / (1 - 2 * c.nu), tr = g[0][0] + g[1][1] + g[2][2];
    auto e = [&](int i, int j) { return 0.5 * (g[i][j] + g[j][i]); };
    return {lambda * tr + 2 * c.mu * e(0, 0), lambda * tr + 2 * c.mu * e(1, 1), lambda * tr + 2 * c.mu * e(2, 2),
            2 * c.mu * e(0, 1), 2 * c.mu * e(1, 2), 2 * c.mu * e(2, 0)};
  }
  Vec3 traction(Vec3 x, Vec3 n) const {
    const auto s6 = stress(x);
    return mul(full_from_sym(s6), n);
  }
};

TEST_CASE("Somigliana identities reproduce an exact exterior field") {
  const ElasticConstants elastic(1000.0, 0.3);
  const PointForceField field{elastic, {0.1, -0.05, 0.08}, {0.3, -0.2, 1.0}};
  const BoundaryMesh mesh = build_boundary_mesh({test::icosphere(1.0, 3)});
  CurrentBoundaryState state;
  for (const Vec3& p : mesh.nodes) state.displacement.push_back(field.u(p));
  for (const Element& e : mesh.elements) {
    std::array<Vec3, 3> t;
    for (int a = 0; a < 3; ++a) t[a] = field.traction(mesh.nodes[e.nodes[a]], e.normal);
    state.traction.push_back(t);
  }
  state.wall_stress.assign(mesh.nodes.size(), {});
  prepare_far_field(mesh, state);
  EvaluationSettings settings;
  settings.quadrature = make_quadrature_settings(6, 2.0, 4.0, 10.0);
  settings.blend_fraction = 0.0;  // the identity alone
  // Linear interpolation of u and t on a 642-node sphere (h ~ 0.15): errors
  // of order h^2 ~ 2% of the peak component at 2.5 h from the wall, less
  // further out.
  for (const Vec3 x : {Vec3{1.3, 0.2, -0.4}, Vec3{0.0, 0.0, 2.0}, Vec3{-3.0, 1.0, 0.5}}) {
    const PointEvaluation ev = evaluate_point(mesh, elastic, state, settings, x);
    REQUIRE_FALSE(ev.inside);
    const Vec3 u = field.u(x);
    const auto s = field.stress(x);
    double s_scale = 0;
    for (double v : s) s_scale = std::max(s_scale, std::fabs(v));
    CAPTURE(x.x, x.y, x.z);
    double s_err = 0;
    for (int c = 0; c < 6; ++c) s_err = std::max(s_err, std::fabs(ev.stress[c] - s[c]) / s_scale);
    const double u_err = norm(ev.displacement - u) / norm(u);
    std::printf("point force at |x| = %.2f: stress error %.5f, displacement error %.5f\n", norm(x), s_err, u_err);
    CHECK(u_err < 0.01);
    CHECK(s_err < 0.02);
  }
  CHECK(evaluate_point(mesh, elastic, state, settings, {0.2, 0.1, -0.3}).inside);
}

}  // namespace
}  // namespace adit::bem
