// The solver contract, checked on a spherical opening (an icosphere built
// here) whose closed-form answer is known: parameters are described with
// defaults in range; a hydrostatic far field gives the Lame wall and
// interior stresses; points inside the opening are flagged; results are
// linear in the far field through set_field_stress; bad input gives an
// adit::Error and a cancelled Progress gives Cancelled.
#include "core/conformance/battery.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/solver.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace adit::core::conformance {
namespace {

constexpr double kRadius = 2.0, kPressure = 10.0;  // m, MPa compression

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// Icosahedron subdivided twice (162 nodes), counter-clockwise seen from the rock.
TriangleSurface sphere() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Triangle> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                             {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                             {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto unit = [](Vec3 p) { return (1.0 / std::sqrt(dot(p, p))) * p; };
  for (Vec3& p : v) p = unit(p);
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(unit(v[a] + v[b]));
      return mid[key] = static_cast<std::uint32_t>(v.size() - 1);
    };
    std::vector<Triangle> next;
    for (const Triangle& tri : f) {
      const std::uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    f = std::move(next);
  }
  TriangleSurface s;
  s.name = "conformance sphere";
  for (const Vec3& p : v) s.vertices.push_back(kRadius * p);
  s.triangles = std::move(f);
  return s;
}

SolveProblem hydrostatic_problem() {
  SolveProblem p;
  p.excavations = {sphere()};
  p.material = {20000.0, 0.25};
  p.field_stress.stress = {kPressure, kPressure, kPressure, 0, 0, 0};
  return p;
}

class CancelledProgress final : public Progress {
 public:
  void report(double, const std::string&) override {}
  bool cancelled() const override { return true; }
};

void check_parameters(const Solver& solver, Report& report) {
  std::string problem;
  for (const ParamDesc& d : solver.parameters()) {
    if (d.name.empty()) problem = "a parameter has no name";
    try {
      validate_value(d, d.default_value);
    } catch (const Error& e) {
      problem = "default of '" + d.name + "' is refused: " + e.what();
    }
  }
  report.expect(problem.empty(), "solver: parameters are described with valid defaults", problem);
}

void check_sphere(const Solver& solver, Report& report) {
  SilentProgress progress;
  const ParamValues params = default_values(solver.parameters());
  std::unique_ptr<Solution> solution = solver.solve(hydrostatic_problem(), params, progress);
  if (!report.expect(solution != nullptr, "solver: solve() returns a solution")) return;
  const SolveStats stats = solution->stats();
  report.expect(stats.nodes == 162 && stats.elements == 320, "solver: stats count the nodes and elements",
                number(stats.nodes) + " nodes, " + number(stats.elements) + " elements");

  // Wall: hoop stress 1.5 p, radial 0. A 162-node sphere is coarse: 10%
  // of p covers any sound method there (the reference BEM is within 7%).
  const std::vector<TriangleSurface> walls = solution->wall_results();
  const Field* s1 = walls.empty() ? nullptr : walls[0].point_fields.find("sigma1");
  const Field* s3 = walls.empty() ? nullptr : walls[0].point_fields.find("sigma3");
  const bool has_fields = walls.size() == 1 && s1 && s3 && s1->size() == 162 && s3->size() == 162 &&
                          walls[0].point_fields.find("displacement") && walls[0].point_fields.find("stress");
  if (report.expect(has_fields, "solver: wall results carry displacement, stress, sigma1 and sigma3 per node")) {
    double worst = 0;
    for (std::size_t i = 0; i < 162; ++i)
      worst = std::max({worst, std::fabs(s1->values[i] - 1.5 * kPressure), std::fabs(s3->values[i])});
    report.expect(worst < 0.1 * kPressure, "solver: sphere wall stresses match the closed form (hydrostatic)",
                  "largest error " + number(worst) + " MPa");
  }

  // Interior (Lame): sigma_RR = p (1 - a^3/R^3), hoop = p (1 + a^3 / (2 R^3)).
  const std::vector<Vec3> points = {{0, 0, 0}, {0.5, 0.3, -0.2}, {3 * kRadius, 0, 0}, {0, -2 * kRadius, 0.5}};
  const std::vector<PointResult> r = solution->evaluate(points, progress);
  if (!report.expect(r.size() == points.size(), "solver: evaluate() answers every point")) return;
  report.expect(r[0].inside && r[1].inside && !r[2].inside && !r[3].inside,
                "solver: points inside the opening are flagged, points in the rock are not");
  double worst = 0;
  for (std::size_t k = 2; k < points.size(); ++k) {
    const Vec3 x = points[k];
    const double R = std::sqrt(dot(x, x)), a3 = std::pow(kRadius / R, 3);
    const Vec3 e = (1.0 / R) * x;
    const double rr = kPressure * (1 - a3), tt = kPressure * (1 + a3 / 2);
    const double exact[6] = {tt + (rr - tt) * e.x * e.x, tt + (rr - tt) * e.y * e.y, tt + (rr - tt) * e.z * e.z,
                             (rr - tt) * e.x * e.y, (rr - tt) * e.y * e.z, (rr - tt) * e.z * e.x};
    for (int c = 0; c < 6; ++c) worst = std::max(worst, std::fabs(r[k].stress[c] - exact[c]));
  }
  report.expect(worst < 0.03 * kPressure, "solver: interior stresses match the closed form (hydrostatic)",
                "largest error " + number(worst) + " MPa");

  // Superposition: twice the far field, twice the stress.
  FieldStress doubled;
  doubled.stress = {2 * kPressure, 2 * kPressure, 2 * kPressure, 0, 0, 0};
  solution->set_field_stress(doubled);
  const std::vector<PointResult> r2 = solution->evaluate({points[2]}, progress);
  double nonlinear = 0;
  for (int c = 0; c < 6; ++c) nonlinear = std::max(nonlinear, std::fabs(r2[0].stress[c] - 2 * r[2].stress[c]));
  report.expect(nonlinear < 1e-6 * kPressure, "solver: set_field_stress gives results linear in the far field",
                "departure " + number(nonlinear) + " MPa");
}

void check_failures(const Solver& solver, Report& report) {
  const ParamValues params = default_values(solver.parameters());
  SilentProgress progress;
  SolveProblem empty = hydrostatic_problem();
  empty.excavations.clear();
  std::string outcome = "no exception";
  try {
    solver.solve(empty, params, progress);
  } catch (const Error&) {
    outcome = "";
  } catch (const std::exception& e) {
    outcome = std::string("not an adit::Error: ") + e.what();
  }
  report.expect(outcome.empty(), "solver: a problem without excavations gives adit::Error", outcome);

  CancelledProgress cancelled;
  outcome = "no exception";
  try {
    solver.solve(hydrostatic_problem(), params, cancelled);
  } catch (const Cancelled&) {
    outcome = "";
  } catch (const std::exception& e) {
    outcome = std::string("not Cancelled: ") + e.what();
  }
  report.expect(outcome.empty(), "solver: a cancelled Progress stops solve() with Cancelled", outcome);
}

void run_solver_battery(const ComponentFactory& make, const BatteryContext&, Report& report) {
  const std::shared_ptr<Solver> solver = make_as<Solver>(make);
  check_parameters(*solver, report);
  check_sphere(*solver, report);
  check_failures(*solver, report);
}

BatteryRegistration registration(Kind::Solver, "solver", run_solver_battery);

}  // namespace
}  // namespace adit::core::conformance
