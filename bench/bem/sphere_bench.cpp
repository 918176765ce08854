// Sphere sequence: assembly and solve times, GMRES iterations, peak memory
// and error against the analytic solution; then a 50^3 grid around the
// ~5,000-node sphere.
//   usage: bench_bem_sphere [max_nodes=11000] [threads=0] [grid_side=50] [min_nodes=0]
#include "analytic_solutions.h"
#include "solve_helpers.h"
#include "test_meshes.h"

#include <adit/progress.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace adit;
using namespace adit::bem::test;

// User + system CPU time of this process (all threads): the work done,
// whatever else the machine is running.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  const long max_nodes = argc > 1 ? std::atol(argv[1]) : 11000;
  const long threads = argc > 2 ? std::atol(argv[2]) : 0;
  const int grid_side = argc > 3 ? std::atoi(argv[3]) : 50;
  const long min_nodes = argc > 4 ? std::atol(argv[4]) : 0;
  const double a = 5.0, E = 40000.0, nu = 0.25;
  const Sym far = {0, 0, -10, 0, 0, 0};  // 10 MPa vertical compression
  auto exact = [&](Vec3 x) { return sphere_general(a, far, E, nu, x); };
  ParamValues params;
  params.set("threads", static_cast<long long>(threads));
  params.set("method", std::string("gmres"));
  std::printf("%7s %8s %10s %10s %8s %6s %10s %9s %9s %9s\n", "nodes", "elements", "assembly_s", "solve_s", "cpu_s",
              "iters", "peak_MB", "wall_max", "wall_rms", "int_1.2a");
  std::unique_ptr<Solution> grid_case;
  for (int frequency : {7, 10, 14, 16, 20, 22, 26, 32}) {
    const long nodes = 10L * frequency * frequency + 2;
    if (nodes > max_nodes) break;
    if (nodes < min_nodes) continue;
    const double cpu0 = cpu_seconds();
    auto solution = run_solver({geodesic_sphere(a, frequency)}, constant_field_from_tension(far), {E, nu}, params);
    const SolveStats st = solution->stats();
    const double cpu = cpu_seconds() - cpu0;
    const ErrorSummary wall = wall_error(*solution, exact, 10.0);
    const ErrorSummary inner = interior_error(*solution, shell_points(1.2 * a, 60), exact, 10.0);
    std::printf("%7zu %8zu %10.2f %10.2f %8.2f %6d %10.0f %9.4f %9.4f %9.4f\n", st.nodes, st.elements,
                st.assembly_seconds, st.solve_seconds, cpu, st.iterations, peak_memory_mb(), wall.max_stress,
                wall.rms_stress, inner.max_stress);
    std::fflush(stdout);
    if (frequency == 22) grid_case = std::move(solution);  // 4,842 nodes
  }
  if (grid_case && grid_side > 1) {
    std::vector<Vec3> points;
    const double half = 3.0 * a, step = 2 * half / (grid_side - 1);
    for (int k = 0; k < grid_side; ++k)
      for (int j = 0; j < grid_side; ++j)
        for (int i = 0; i < grid_side; ++i) points.push_back({-half + i * step, -half + j * step, -half + k * step});
    SilentProgress progress;
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    const std::vector<PointResult> res = grid_case->evaluate(points, progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - cpu0;
    std::size_t inside = 0;
    double worst = 0;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const double R = std::sqrt(dot(points[p], points[p]));
      if (res[p].inside) {
        ++inside;
        if (R > 1.02 * a) worst = 1e9;
        continue;
      }
      if (R < 1.2 * a) continue;
      const ElasticField ref = exact(points[p]);
      for (int c = 0; c < 6; ++c) worst = std::max(worst, std::fabs(-res[p].stress[c] - ref.stress[c]) / 10.0);
    }
    std::printf("grid %d^3 = %zu points around %zu nodes: %.2f s (cpu %.2f s), %zu inside, max error (R >= 1.2a) %.4f, peak %.0f MB\n",
                grid_side, points.size(), grid_case->stats().nodes, seconds, cpu, inside, worst, peak_memory_mb());
  }
  return 0;
}
