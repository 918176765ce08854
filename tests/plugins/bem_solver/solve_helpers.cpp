#include "solve_helpers.h"

#include "bem_solver.h"

#include <adit/progress.h>

#include <algorithm>
#include <cmath>

namespace adit::bem::test {

std::unique_ptr<Solution> run_solver(const std::vector<TriangleSurface>& surfaces, const FieldStress& field,
                                     Material material, ParamValues params) {
  SolveProblem problem;
  problem.excavations = surfaces;
  problem.material = material;
  problem.field_stress = field;
  SilentProgress progress;
  return BemSolver().solve(problem, params, progress);
}

FieldStress constant_field_from_tension(const Sym& tension) {
  FieldStress f;
  for (int c = 0; c < 6; ++c) f.stress[c] = -tension[c];
  return f;
}

namespace {

void accumulate(ErrorSummary& e, const Sym& got_compression, const Sym& exact_tension, double scale, double& sum2,
                std::size_t& count) {
  for (int c = 0; c < 6; ++c) {
    const double d = std::fabs(-got_compression[c] - exact_tension[c]) / scale;
    e.max_stress = std::max(e.max_stress, d);
    sum2 += d * d;
    ++count;
  }
}

}  // namespace

ErrorSummary wall_error(const Solution& solution, const std::function<ElasticField(Vec3)>& exact, double scale) {
  ErrorSummary e;
  double sum2 = 0, u_max = 0, du_max = 0;
  std::size_t count = 0;
  for (const TriangleSurface& s : solution.wall_results()) {
    const Field& stress = *s.point_fields.find("stress");
    const Field& disp = *s.point_fields.find("displacement");
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
      const ElasticField ref = exact(s.vertices[v]);
      Sym got;
      std::copy(stress.values.begin() + 6 * v, stress.values.begin() + 6 * v + 6, got.begin());
      accumulate(e, got, ref.stress, scale, sum2, count);
      const Vec3 u{disp.values[3 * v], disp.values[3 * v + 1], disp.values[3 * v + 2]};
      du_max = std::max(du_max, std::sqrt(dot(u - ref.displacement, u - ref.displacement)));
      u_max = std::max(u_max, std::sqrt(dot(ref.displacement, ref.displacement)));
    }
  }
  e.rms_stress = std::sqrt(sum2 / count);
  e.max_displacement = du_max / u_max;
  return e;
}

ErrorSummary interior_error(const Solution& solution, const std::vector<Vec3>& points,
                            const std::function<ElasticField(Vec3)>& exact, double scale) {
  SilentProgress progress;
  const std::vector<PointResult> results = solution.evaluate(points, progress);
  ErrorSummary e;
  double sum2 = 0, u_max = 0, du_max = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const ElasticField ref = exact(points[p]);
    if (results[p].inside) {
      e.max_stress = 1e9;  // a rock point flagged inside is a failure
      continue;
    }
    accumulate(e, results[p].stress, ref.stress, scale, sum2, count);
    const Vec3 d = results[p].displacement - ref.displacement;
    du_max = std::max(du_max, std::sqrt(dot(d, d)));
    u_max = std::max(u_max, std::sqrt(dot(ref.displacement, ref.displacement)));
  }
  e.rms_stress = count ? std::sqrt(sum2 / count) : 0;
  e.max_displacement = u_max > 0 ? du_max / u_max : 0;
  return e;
}

std::vector<Vec3> shell_points(double R, int count, Vec3 centre) {
  // Fibonacci sphere, rotated off the mesh axes.
  std::vector<Vec3> pts;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1 - z * z), phi = golden * i + 0.3;
    pts.push_back(centre + R * Vec3{r * std::cos(phi), r * std::sin(phi), z});
  }
  return pts;
}

}  // namespace adit::bem::test
