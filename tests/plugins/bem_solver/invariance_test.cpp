// Properties any correct solver has, independent of analytic solutions:
// translation and rotation invariance, linearity in the far field,
// superposition equal to a fresh solve, determinism, and clean failures.
#include "bem_solver.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <adit/error.h>
#include <adit/viz/principal_stress.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

namespace adit::bem::test {
namespace {

const Material kRock{30000.0, 0.2};

// An ellipsoid-like opening without symmetry: a stretched, sheared icosphere.
TriangleSurface odd_opening(Vec3 offset = {}) {
  TriangleSurface s = icosphere(1.0, 2);
  for (Vec3& v : s.vertices) v = offset + Vec3{3.0 * v.x + 0.4 * v.z, 1.5 * v.y, 2.0 * v.z};
  return s;
}

std::vector<double> field_values(const Solution& s, const char* name, bool cells = false) {
  std::vector<double> all;
  for (const TriangleSurface& w : s.wall_results()) {
    const Field* f = cells ? w.cell_fields.find(name) : w.point_fields.find(name);
    REQUIRE(f != nullptr);
    all.insert(all.end(), f->values.begin(), f->values.end());
  }
  return all;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

FieldStress general_field() {
  FieldStress f;
  f.stress = {20, 12, 30, 3, -2, 4};  // compression positive, MPa
  return f;
}

// Both solvers. The dense one differs only by rounding; the compressed one
// may also pick other ACA pivots on the moved model: 10x its tolerance.
struct Method {
  std::string name;
  double rounding;  // relative difference allowed between equivalent models
};

Method method_named(const std::string& name) { return {name, name == "compressed" ? 1e-4 : 0.0}; }

ParamValues params_for(const Method& m) {
  ParamValues p;
  p.set("method", m.name);
  return p;
}

TEST_CASE("translating the model by 1e6 m changes nothing") {
  const Method method = method_named(GENERATE(as<std::string>{}, "dense", "compressed"));
  CAPTURE(method.name);
  const auto base = run_solver({odd_opening()}, general_field(), kRock, params_for(method));
  const auto moved = run_solver({odd_opening({1e6, -2e6, 1e6})}, general_field(), kRock, params_for(method));
  const auto s0 = field_values(*base, "stress"), s1 = field_values(*moved, "stress");
  const auto u0 = field_values(*base, "displacement"), u1 = field_values(*moved, "displacement");
  // The solver works relative to the mesh centre, so only the rounding of
  // the input coordinates (1e6 * 2e-16 ~ 1e-10 m on 1 m elements) remains.
  const double allowed = std::max(1e-6, method.rounding);
  CHECK(max_diff(s0, s1) < allowed * max_abs(s0));
  CHECK(max_diff(u0, u1) < allowed * max_abs(u0));
  SilentProgress progress;
  const Vec3 p{4.0, 1.0, -1.0};
  const auto r0 = base->evaluate({p}, progress), r1 = moved->evaluate({p + Vec3{1e6, -2e6, 1e6}}, progress);
  for (int c = 0; c < 6; ++c) CHECK(r1[0].stress[c] == Approx(r0[0].stress[c]).margin(allowed * 30));
}

TEST_CASE("rotating model and far field together rotates the result") {
  // Rotation about z by 90 degrees: (x, y, z) -> (-y, x, z).
  auto rotate = [](Vec3 v) { return Vec3{-v.y, v.x, v.z}; };
  TriangleSurface rotated = odd_opening();
  for (Vec3& v : rotated.vertices) v = rotate(v);
  const FieldStress f = general_field();
  FieldStress fr = f;  // R sigma R^T for this rotation
  fr.stress = {f.stress[1], f.stress[0], f.stress[2], -f.stress[3], f.stress[5], -f.stress[4]};
  const Method method = method_named(GENERATE(as<std::string>{}, "dense", "compressed"));
  CAPTURE(method.name);
  const auto a = run_solver({odd_opening()}, f, kRock, params_for(method));
  const auto b = run_solver({rotated}, fr, kRock, params_for(method));
  const auto sa = field_values(*a, "stress"), sb = field_values(*b, "stress");
  const auto ua = field_values(*a, "displacement"), ub = field_values(*b, "displacement");
  double worst_s = 0, worst_u = 0;
  for (std::size_t n = 0; n < sa.size() / 6; ++n) {
    const double* s = &sa[6 * n];
    const double expected[6] = {s[1], s[0], s[2], -s[3], s[5], -s[4]};
    for (int c = 0; c < 6; ++c) worst_s = std::max(worst_s, std::fabs(sb[6 * n + c] - expected[c]));
    const double* u = &ua[3 * n];
    const double ue[3] = {-u[1], u[0], u[2]};
    for (int c = 0; c < 3; ++c) worst_u = std::max(worst_u, std::fabs(ub[3 * n + c] - ue[c]));
  }
  // The mesh is rotated exactly (90 degrees), so only rounding differs.
  CHECK(worst_s < std::max(1e-8, method.rounding) * max_abs(sa));
  CHECK(worst_u < std::max(1e-8, method.rounding) * max_abs(ua));
}

TEST_CASE("results are linear in the far field and superposition equals a new solve") {
  const Method method = method_named(GENERATE(as<std::string>{}, "dense", "compressed"));
  CAPTURE(method.name);
  const auto solution = run_solver({odd_opening()}, general_field(), kRock, params_for(method));
  const auto s1 = field_values(*solution, "stress");
  FieldStress doubled = general_field();
  for (double& v : doubled.stress) v *= -2.5;
  solution->set_field_stress(doubled);
  const auto s2 = field_values(*solution, "stress");
  for (std::size_t i = 0; i < s1.size(); ++i) CHECK(s2[i] == Approx(-2.5 * s1[i]).margin(1e-9 * max_abs(s1)));

  FieldStress gravity;
  gravity.gravitational = true;
  gravity.reference_elevation = 50.0;
  gravity.stress = {1, 1, 1, 0, 0, 0};
  gravity.gradient = {0.02, 0.015, 0.027, 0.001, 0, 0};
  solution->set_field_stress(gravity);
  const auto superposed = field_values(*solution, "stress");
  const auto superposed_u = field_values(*solution, "displacement");
  const auto fresh = run_solver({odd_opening()}, gravity, kRock, params_for(method));
  CHECK(max_diff(superposed, field_values(*fresh, "stress")) < 1e-9 * max_abs(superposed));
  CHECK(max_diff(superposed_u, field_values(*fresh, "displacement")) < 1e-9 * max_abs(superposed_u));
  // A reference elevation below the opening is refused, naming the problem.
  gravity.reference_elevation = 0.0;
  CHECK_THROWS_WITH(solution->set_field_stress(gravity), Catch::Contains("reference elevation"));
}

TEST_CASE("gravitational far field: wall stress follows the depth gradient") {
  // A hydrostatic gradient about a sphere: at every wall node the hoop
  // stress is 1.5 times the local far field to first order in a/depth.
  FieldStress gravity;
  gravity.gravitational = true;
  gravity.reference_elevation = 1000.0;
  gravity.gradient = {0.027, 0.027, 0.027, 0, 0, 0};
  const Method method = method_named(GENERATE(as<std::string>{}, "dense", "compressed"));
  CAPTURE(method.name);
  const auto solution = run_solver({icosphere(2.0, 3)}, gravity, kRock, params_for(method));
  const TriangleSurface wall = solution->wall_results()[0];
  const Field& s1 = *wall.point_fields.find("sigma1");
  // The linear part of the field changes the wall stress by O(gradient a),
  // here 0.027 * 2 = 0.054 MPa against 27 MPa: allow the 642-node error (3%) plus that.
  for (std::size_t v = 0; v < wall.vertices.size(); ++v) {
    const double far = 0.027 * (1000.0 - wall.vertices[v].z);
    CHECK(s1.values[v] == Approx(1.5 * far).epsilon(0.035));
  }
}

TEST_CASE("assembly is deterministic for any thread count") {
  ParamValues one, two;
  one.set("threads", 1LL);
  two.set("threads", 2LL);
  one.set("method", std::string("lu"));
  two.set("method", std::string("lu"));
  const auto a = run_solver({odd_opening()}, general_field(), kRock, one);
  const auto b = run_solver({odd_opening()}, general_field(), kRock, two);
  CHECK(field_values(*a, "displacement") == field_values(*b, "displacement"));
}

TEST_CASE("GMRES and dense LU agree") {
  ParamValues lu, gmres;
  lu.set("method", std::string("lu"));
  gmres.set("method", std::string("gmres"));
  gmres.set("tolerance", 1e-10);
  const auto a = run_solver({odd_opening()}, general_field(), kRock, lu);
  const auto b = run_solver({odd_opening()}, general_field(), kRock, gmres);
  CHECK(a->stats().method == "dense LU");
  CHECK(b->stats().method == "GMRES + block Jacobi");
  CHECK(b->stats().iterations > 0);
  CHECK(b->stats().residual < 1e-10);
  const auto ua = field_values(*a, "displacement");
  CHECK(max_diff(ua, field_values(*b, "displacement")) < 1e-7 * max_abs(ua));
}

TEST_CASE("two openings far apart each behave like the opening alone") {
  const Method method = method_named(GENERATE(as<std::string>{}, "dense", "compressed"));
  CAPTURE(method.name);
  const auto alone = run_solver({icosphere(1.0, 2)}, general_field(), kRock, params_for(method));
  const auto pair = run_solver({icosphere(1.0, 2), icosphere(1.0, 2, {40.0, 0, 0})}, general_field(), kRock,
                               params_for(method));
  const auto s_alone = field_values(*alone, "stress");
  const auto walls = pair->wall_results();
  REQUIRE(walls.size() == 2);
  const Field& s_first = *walls[0].point_fields.find("stress");
  // Interaction decays as (a / d)^3 = 1.6e-5 of the far field.
  CHECK(max_diff(s_alone, s_first.values) < 1e-3 * max_abs(s_alone));
}

TEST_CASE("bad input and cancellation fail cleanly") {
  TriangleSurface broken = icosphere(1.0, 1);
  broken.triangles[3][1] = 999;
  CHECK_THROWS_WITH(run_solver({broken}, general_field(), kRock), Catch::Contains("triangle 4"));
  TriangleSurface flat = icosphere(1.0, 1);
  flat.triangles[0] = {flat.triangles[0][0], flat.triangles[0][0], flat.triangles[0][1]};
  CHECK_THROWS_WITH(run_solver({flat}, general_field(), kRock), Catch::Contains("degenerate"));
  CHECK_THROWS_AS(run_solver({icosphere(1.0, 1)}, general_field(), {-5.0, 0.25}), Error);

  struct CancelAtOnce final : Progress {
    void report(double, const std::string&) override {}
    bool cancelled() const override { return true; }
  } cancel;
  SolveProblem problem;
  problem.excavations = {icosphere(1.0, 2)};
  problem.field_stress = general_field();
  CHECK_THROWS_AS(BemSolver().solve(problem, {}, cancel), Cancelled);
}

TEST_CASE("principal stresses and their directions are reported in the model frame") {
  // Uniaxial vertical compression: far from the sphere sigma1 is vertical
  // (plunge 90); at the equator the wall sigma1 is also vertical.
  FieldStress f;
  f.stress = {0, 0, 10, 0, 0, 0};
  const auto solution = run_solver({icosphere(1.0, 2)}, f, kRock);
  SilentProgress progress;
  const PointResult far = solution->evaluate({{0, 30, 0}}, progress)[0];
  CHECK(far.stress[2] == Approx(10).epsilon(0.01));
  const TriangleSurface wall = solution->wall_results()[0];
  const Field& plunge = *wall.point_fields.find("sigma1_plunge");
  for (std::size_t v = 0; v < wall.vertices.size(); ++v) {
    const Vec3 p = wall.vertices[v];
    if (std::fabs(p.z) < 1e-9 && std::fabs(p.x) < 1e-9) {  // equator on the y axis
      CHECK(plunge.values[v] == Approx(90).margin(0.5));
    }
  }
}

TEST_CASE("trend is clockwise from north and plunge positive downward") {
  // sigma = 10 d d^T + 2 I with d at trend 30, plunge 0; then d at trend 270, plunge 45.
  const double c30 = std::cos(3.14159265358979323846 / 6), s30 = 0.5;
  viz::PrincipalStresses p = viz::principal_stresses({2 + 10 * s30 * s30, 2 + 10 * c30 * c30, 2, 10 * s30 * c30, 0, 0});
  CHECK(p.values[0] == Approx(12));
  CHECK(p.values[2] == Approx(2));
  CHECK(viz::trend_plunge(p.axes[0]).trend == Approx(30));
  CHECK(viz::trend_plunge(p.axes[0]).plunge == Approx(0).margin(1e-9));
  const double h = std::sqrt(0.5);  // d = (-h, 0, -h): west and down
  p = viz::principal_stresses({5 * h * h, 0, 5 * h * h, 0, 0, 5 * h * h});
  CHECK(p.values[0] == Approx(5));
  CHECK(viz::trend_plunge(p.axes[0]).trend == Approx(270));
  CHECK(viz::trend_plunge(p.axes[0]).plunge == Approx(45));
  CHECK(p.axes[0].z < 0);
}

TEST_CASE("wall principal directions follow the one convention: right-handed, sigma1 and sigma2 downward") {
  // A general far field around a sphere: every wall node's triad.
  const auto solution = run_solver({icosphere(1.0, 2)}, general_field(), kRock);
  const TriangleSurface wall = solution->wall_results()[0];
  const Field& stress = *wall.point_fields.find("stress");
  const Field* dir[3] = {wall.point_fields.find("sigma1_direction"), wall.point_fields.find("sigma2_direction"),
                         wall.point_fields.find("sigma3_direction")};
  const Field* value[3] = {wall.point_fields.find("sigma1"), wall.point_fields.find("sigma2"),
                           wall.point_fields.find("sigma3")};
  const Field* plunge = wall.point_fields.find("sigma3_plunge");
  for (const Field* f : dir) REQUIRE(f);
  for (const Field* f : value) REQUIRE(f);
  REQUIRE(plunge);
  std::size_t right_handed = 0;
  for (std::size_t v = 0; v < wall.vertices.size(); ++v) {
    Vec3 e[3];
    for (int k = 0; k < 3; ++k) e[k] = {dir[k]->values[3 * v], dir[k]->values[3 * v + 1], dir[k]->values[3 * v + 2]};
    if (dot(cross(e[0], e[1]), e[2]) > 1 - 1e-12) ++right_handed;
    CHECK(e[0] == viz::lower_hemisphere(e[0]));
    CHECK(e[1] == viz::lower_hemisphere(e[1]));
    CHECK(value[0]->values[v] >= value[1]->values[v]);
    CHECK(value[1]->values[v] >= value[2]->values[v]);
    CHECK(plunge->values[v] >= 0);
    // R diag(s) R^T is the stress itself.
    const double* s = &stress.values[6 * v];
    double rebuilt[6] = {0, 0, 0, 0, 0, 0}, scale = 0;
    for (int k = 0; k < 3; ++k) {
      const double l = value[k]->values[v];
      const Vec3 u = e[k];
      rebuilt[0] += l * u.x * u.x, rebuilt[1] += l * u.y * u.y, rebuilt[2] += l * u.z * u.z;
      rebuilt[3] += l * u.x * u.y, rebuilt[4] += l * u.y * u.z, rebuilt[5] += l * u.z * u.x;
    }
    for (int c = 0; c < 6; ++c) scale = std::max(scale, std::fabs(s[c]));
    for (int c = 0; c < 6; ++c) CHECK(std::fabs(rebuilt[c] - s[c]) <= 1e-12 * scale);
  }
  CHECK(right_handed == wall.vertices.size());
}

}  // namespace
}  // namespace adit::bem::test
