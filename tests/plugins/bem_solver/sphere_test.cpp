// Spherical cavity against the closed-form solutions (hydrostatic: Lame;
// uniaxial: Southwell & Gough, Goodier), with the error falling as the
// icosphere is refined.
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

TEST_CASE("analytic sphere fields agree with the hydrostatic closed form") {
  // Three uniaxial solutions superposed must give the Lame solution: checks
  // the transcription of the Southwell-Gough and Goodier formulas.
  const double p = 10.0, mu = kE / (2 * (1 + kNu));
  for (const Vec3 x : {Vec3{5.0, 0, 0}, Vec3{3.0, -4.0, 2.5}, Vec3{0.5, 1.0, -9.0}}) {
    const ElasticField f = sphere_general(kRadius, {-p, -p, -p, 0, 0, 0}, kE, kNu, x);
    const double R = std::sqrt(dot(x, x)), a3 = std::pow(kRadius / R, 3);
    const double s_rr = -p * (1 - a3), s_tt = -p * (1 + a3 / 2);
    const Vec3 er = (1.0 / R) * x;
    // sigma = s_tt I + (s_rr - s_tt) er er
    const double exact[6] = {s_tt + (s_rr - s_tt) * er.x * er.x, s_tt + (s_rr - s_tt) * er.y * er.y,
                             s_tt + (s_rr - s_tt) * er.z * er.z, (s_rr - s_tt) * er.x * er.y,
                             (s_rr - s_tt) * er.y * er.z, (s_rr - s_tt) * er.z * er.x};
    for (int c = 0; c < 6; ++c) CHECK(f.stress[c] == Approx(exact[c]).margin(1e-9 * p));
    const double uR = -p * std::pow(kRadius, 3) / (4 * mu * R * R);
    CHECK(f.displacement.x == Approx(uR * er.x).margin(1e-15));
    CHECK(f.displacement.z == Approx(uR * er.z).margin(1e-15));
  }
  // Spot values from the reference: equator sigma_zz = 2.022 T for nu = 0.25.
  CHECK(sphere_uniaxial_z(1, 1, kE, 0.25, {1, 0, 0}).stress[2] == Approx(23.25 / 11.5).epsilon(1e-12));
  // Pole: sigma_xx = -3T (1 + 5nu) / (2 (7 - 5nu)).
  CHECK(sphere_uniaxial_z(1, 1, kE, 0.25, {0, 0, 1}).stress[0] == Approx(-6.75 / 11.5).epsilon(1e-12));
}

struct Case {
  const char* name;
  Sym far;  // tension positive
};

// Both solvers: the dense matrix and the compressed one (the latter at its
// default tolerance 1e-5, far below these discretisation errors).
ParamValues method_params(const std::string& method) {
  ParamValues p;
  p.set("method", method);
  return p;
}

TEST_CASE("sphere: wall and interior errors fall with refinement") {
  const std::string method = GENERATE(as<std::string>{}, "dense", "compressed");
  CAPTURE(method);
  const Case cases[] = {{"hydrostatic p = 10 MPa", {-10, -10, -10, 0, 0, 0}},
                        {"uniaxial sigma_zz = -10 MPa", {0, 0, -10, 0, 0, 0}}};
  for (const Case& c : cases) {
    auto exact = [&](Vec3 x) { return sphere_general(kRadius, c.far, kE, kNu, x); };
    double previous_wall = 1e9, previous_interior = 1e9, previous_u = 1e9;
    for (int level : {2, 3}) {
      const auto solution =
          run_solver({icosphere(kRadius, level)}, constant_field_from_tension(c.far), {kE, kNu}, method_params(method));
      const ErrorSummary wall = wall_error(*solution, exact, 10.0);
      const ErrorSummary inner = interior_error(*solution, shell_points(1.5 * kRadius, 40), exact, 10.0);
      std::printf("sphere %-10s %-28s %5zu nodes: wall max %.4f rms %.4f, u max %.4f; interior(1.5a) max %.4f, u %.4f\n",
                  method.c_str(), c.name, solution->stats().nodes, wall.max_stress, wall.rms_stress, wall.max_displacement,
                  inner.max_stress, inner.max_displacement);
      CHECK(wall.rms_stress < previous_wall);
      CHECK(inner.max_stress < previous_interior);
      CHECK(wall.max_displacement < previous_u);
      previous_wall = wall.rms_stress;
      previous_interior = inner.max_stress;
      previous_u = wall.max_displacement;
    }
    // 642 nodes (h ~ 0.15 a): wall within 5% of the far field, interior at
    // 1.5 a within 1%, displacements within 2%; refinement halves these.
    CHECK(previous_wall < 0.05);
    CHECK(previous_interior < 0.01);
    CHECK(previous_u < 0.02);
  }
}

TEST_CASE("sphere: stresses close to the wall blend smoothly into the wall values") {
  const std::string method = GENERATE(as<std::string>{}, "dense", "compressed");
  CAPTURE(method);
  const Sym far = {0, 0, -10, 0, 0, 0};
  auto exact = [&](Vec3 x) { return sphere_general(kRadius, far, kE, kNu, x); };
  const auto solution =
      run_solver({icosphere(kRadius, 3)}, constant_field_from_tension(far), {kE, kNu}, method_params(method));
  // 642 nodes, h ~ 0.15 a: 1.02 a and 1.05 a lie inside the blend zone
  // (half an element), 1.1 a just outside it. Errors there stay at the wall
  // level (4.5% of the far field, see above), not the blow-up of the bare
  // identity near its singular kernels.
  for (double ratio : {1.02, 1.05, 1.1}) {
    const ErrorSummary e = interior_error(*solution, shell_points(ratio * kRadius, 40), exact, 10.0);
    std::printf("sphere uniaxial near wall R = %.2f a: stress max %.4f, u max %.4f\n", ratio, e.max_stress,
                e.max_displacement);
    CHECK(e.max_stress < 0.05);
    CHECK(e.max_displacement < 0.03);
  }
}

TEST_CASE("sphere: points exactly on the wall are rock with the wall's own stresses") {
  const Sym far = {0, 0, -10, 0, 0, 0};
  const TriangleSurface mesh = icosphere(kRadius, 3);
  const auto solution = run_solver({mesh}, constant_field_from_tension(far), {kE, kNu});
  // The nodes, and the centroids of the triangles (on their faces): none
  // may come out inside the opening.
  std::vector<Vec3> on_wall = mesh.vertices;
  for (const Triangle& t : mesh.triangles)
    on_wall.push_back((1.0 / 3.0) * (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]));
  SilentProgress progress;
  const std::vector<PointResult> results = solution->evaluate(on_wall, progress);
  std::size_t inside = 0;
  for (const PointResult& r : results) inside += r.inside;
  CHECK(inside == 0);
  // At a node the value is the wall's nodal stress exactly.
  const std::vector<TriangleSurface> walls = solution->wall_results();
  const Field* stress = walls.at(0).point_fields.find("stress");
  REQUIRE(stress);
  double worst = 0;
  for (std::size_t n = 0; n < mesh.vertices.size(); ++n)
    for (int c = 0; c < 6; ++c) worst = std::max(worst, std::abs(results[n].stress[c] - stress->values[6 * n + c]));
  CHECK(worst < 1e-9);
}

}  // namespace
}  // namespace adit::bem::test
