// The compressed solver on mine-sized models: a sequence of spheres up to
// 40,000 nodes, a row of caverns and a block of stopes, with the dense solver's figures
// side by side where it fits; then grids around the two-sphere model and
// the 20,000-node sphere.
//   usage: bench_bem_compressed [max_nodes=40000] [threads=0] [dense_max_nodes=5000]
//                               [grid_max_side=100] [min_nodes=0]
#include "analytic_solutions.h"
#include "bem_solution.h"
#include "solve_helpers.h"
#include "stage_clock.h"
#include "test_meshes.h"

#include <adit/progress.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace adit;
using namespace adit::bem::test;

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

const double kE = 40000.0, kNu = 0.25, kRadius = 5.0;
const Sym kFar = {0, 0, -10, 0, 0, 0};  // 10 MPa vertical compression, tension positive

struct Row {
  std::string model;
  bool sphere = false;
};

void print_header() {
  std::printf("%-10s %-10s %7s %8s %9s %8s %8s %6s %9s %9s %9s %7s %9s %9s %9s\n", "model",
              "method", "nodes", "elements", "assembly_s", "solve_s", "cpu_s", "iters", "matrix_MB",
              "estim_MB", "peak_MB", "ratio%", "wall_max", "wall_rms", "int_1.2a");
  std::printf("  (estim_MB: the matrix_MB that the solver estimated before assembling)\n");
  std::printf(
      "  (each compressed solve is followed by its stages, wall/cpu seconds: near = dense near\n"
      "  field, far = ACA + recompression of the far blocks (their CPU apart, and the mean rank\n"
      "  before -> after recompression, and span/N: the far blocks' rows + columns per node,\n"
      "  which grows with the block tree's levels), diagonal = row sums, loads = right-hand "
      "sides,\n"
      "  jacobi = LU of the diagonal leaves, gmres = iterations (products of H among them))\n");
}

std::string stage(const char* name, const bem::StageTime& t) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.2f/%.2f", name, t.wall, t.cpu);
  return text;
}

void print_stages(const bem::CompressedFigures& f, std::size_t nodes) {
  const bem::CompressedStages& s = f.stages;
  std::printf(
      "  stages: %s | %s (aca %.2f, recompression %.2f; rank %.1f -> %.1f; span/N %.0f) | %s | "
      "%s | %s | %s (%d products %.2f/%.2f)\n",
      stage("near", s.near).c_str(), stage("far", s.far).c_str(), s.aca_cpu, s.recompression_cpu,
      s.aca_mean_rank, f.mean_rank, s.far_span / double(nodes),
      stage("diagonal", s.diagonal).c_str(), stage("loads", s.loads).c_str(),
      stage("jacobi", s.preconditioner).c_str(), stage("gmres", s.gmres).c_str(), s.products,
      s.product.wall, s.product.cpu);
}

// Compressed sphere solves (nodes, assembly + solve wall and CPU seconds)
// for the growth exponent.
struct Growth {
  double nodes, wall, cpu;
};
// Compressed solves of each sequence (spheres, stopes), in order.
std::map<std::string, std::vector<Growth>> growth;

std::unique_ptr<Solution> run_case(const Row& row, const std::vector<TriangleSurface>& surfaces,
                                   const std::string& method, long threads) {
  ParamValues params;
  params.set("threads", static_cast<long long>(threads));
  params.set("method", method);
  const double cpu0 = bem::process_cpu_seconds();
  auto solution = run_solver(surfaces, constant_field_from_tension(kFar), {kE, kNu}, params);
  const double cpu = bem::process_cpu_seconds() - cpu0;
  const SolveStats st = solution->stats();
  const auto& figures = dynamic_cast<const bem::BemSolution&>(*solution).data().compressed;
  const bool compressed = st.method.find("compressed") != std::string::npos;
  const double n_dof = 3.0 * st.nodes;
  const double matrix_mb = compressed ? figures.matrix_bytes / 1e6 : 8 * n_dof * n_dof / 1e6;
  const double estimate_mb = compressed ? figures.estimated_matrix_bytes / 1e6 : 0;
  char errors[64] = "        -         -         -";
  if (row.sphere) {
    auto exact = [&](Vec3 x) { return sphere_general(kRadius, kFar, kE, kNu, x); };
    const ErrorSummary wall = wall_error(*solution, exact, 10.0);
    const ErrorSummary inner =
        interior_error(*solution, shell_points(1.2 * kRadius, 60), exact, 10.0);
    std::snprintf(errors, sizeof errors, "%9.4f %9.4f %9.4f", wall.max_stress, wall.rms_stress,
                  inner.max_stress);
  }
  std::printf("%-10s %-10s %7zu %8zu %9.2f %8.2f %8.2f %6d %9.0f %9.0f %9.0f %7.2f %s\n",
              row.model.c_str(), compressed ? "compressed" : method.c_str(), st.nodes, st.elements,
              st.assembly_seconds, st.solve_seconds, cpu, st.iterations, matrix_mb, estimate_mb,
              peak_memory_mb(), 100.0 * matrix_mb / (8 * n_dof * n_dof / 1e6), errors);
  if (compressed) print_stages(figures, st.nodes);
  std::fflush(stdout);
  if (compressed)
    growth[row.model].push_back({double(st.nodes), st.assembly_seconds + st.solve_seconds, cpu});
  return solution;
}

// Slope of log(time) against log(N) between successive sizes and over the
// whole sequence; N log N has a slope of about 1.1 over these sizes.
void print_growth(const std::string& model) {
  const std::vector<Growth>& series = growth[model];
  if (series.size() < 2) return;
  auto slope = [](const Growth& a, const Growth& b, double Growth::*t) {
    return std::log(b.*t / a.*t) / std::log(b.nodes / a.nodes);
  };
  auto nlogn = [](const Growth& a, const Growth& b) {
    return std::log(b.nodes * std::log(b.nodes) / (a.nodes * std::log(a.nodes))) /
           std::log(b.nodes / a.nodes);
  };
  std::printf(
      "growth of the compressed %s solves (time ~ N^k; N log N would give the last column):\n",
      model.c_str());
  for (std::size_t k = 1; k < series.size(); ++k) {
    const Growth &a = series[k - 1], &b = series[k];
    std::printf("  %6.0f -> %6.0f nodes: k = %.2f (wall), %.2f (cpu); N log N: %.2f\n", a.nodes,
                b.nodes, slope(a, b, &Growth::wall), slope(a, b, &Growth::cpu), nlogn(a, b));
  }
  if (series.size() < 3) return;
  const Growth &a = series.front(), &b = series.back();
  std::printf("  %6.0f -> %6.0f nodes: k = %.2f (wall), %.2f (cpu); N log N: %.2f\n", a.nodes,
              b.nodes, slope(a, b, &Growth::wall), slope(a, b, &Growth::cpu), nlogn(a, b));
  std::fflush(stdout);
}

std::size_t node_count(const std::vector<TriangleSurface>& surfaces) {
  std::size_t nodes = 0;
  for (const TriangleSurface& s : surfaces) nodes += s.vertices.size();
  return nodes;
}

// Largest difference of the wall stresses of two solves of one model,
// relative to the largest wall stress.
double wall_stress_difference(const Solution& a, const Solution& b) {
  double diff = 0, scale = 0;
  const auto wa = a.wall_results(), wb = b.wall_results();
  for (std::size_t s = 0; s < wa.size(); ++s) {
    const Field *fa = wa[s].point_fields.find("stress"), *fb = wb[s].point_fields.find("stress");
    if (!fa || !fb) return -1;
    for (std::size_t k = 0; k < fa->values.size(); ++k) {
      diff = std::max(diff, std::fabs(fa->values[k] - fb->values[k]));
      scale = std::max(scale, std::fabs(fa->values[k]));
    }
  }
  return diff / scale;
}

// A block of 4 x 3 open stopes, 15 m x 25 m in plan and 30 m high, with
// 10 m pillars between them: 12 closed boxes meshed at `spacing`.
std::vector<TriangleSurface> stope_block(double spacing) {
  std::vector<TriangleSurface> out;
  const double width = 15, length = 25, height = 30, pillar = 10;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const Vec3 lo{(i - 2) * (width + pillar) + 0.5 * pillar,
                    (j - 1.5) * (length + pillar) + 0.5 * pillar, -0.5 * height};
      TriangleSurface s = closed_box(lo, lo + Vec3{width, length, height}, spacing);
      s.name = "stope " + std::to_string(j + 1) + "-" + std::to_string(i + 1);
      out.push_back(std::move(s));
    }
  return out;
}

// Six parallel caverns (radius 6 m, 80 m long, 25 m apart), like a row of powerhouse caverns.
std::vector<TriangleSurface> caverns(int segments) {
  std::vector<TriangleSurface> out;
  for (int k = 0; k < 6; ++k) {
    TriangleSurface c = cylinder(6.0, -40.0, 40.0, segments);
    for (Vec3& v : c.vertices) v = v + Vec3{25.0 * k, 0, 0};
    c.name = "cavern " + std::to_string(k + 1);
    out.push_back(std::move(c));
  }
  return out;
}

void grid_case(const Solution& solution, const std::string& label, double half, int side,
               double sphere_radius) {
  std::vector<Vec3> points;
  const double step = 2 * half / (side - 1);
  for (int k = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i)
        points.push_back({-half + i * step, -half + j * step, -half + k * step});
  SilentProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = bem::process_cpu_seconds();
  const std::vector<PointResult> res = solution.evaluate(points, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t inside = 0;
  for (const PointResult& r : res) inside += r.inside;
  double worst = 0;
  if (sphere_radius > 0)
    for (std::size_t p = 0; p < points.size(); ++p) {
      const double R = norm(points[p]);
      if (res[p].inside || R < 1.2 * sphere_radius) continue;
      const ElasticField ref = sphere_general(sphere_radius, kFar, kE, kNu, points[p]);
      for (int c = 0; c < 6; ++c)
        worst = std::max(worst, std::fabs(-res[p].stress[c] - ref.stress[c]) / 10.0);
    }
  std::printf(
      "grid %3d^3 = %7zu points around %-24s %7zu nodes: %7.2f s (cpu %7.2f s), %zu inside, max "
      "error "
      "(R >= 1.2a) %.4f\n",
      side, points.size(), label.c_str(), solution.stats().nodes, seconds,
      bem::process_cpu_seconds() - cpu0, inside, worst);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const long max_nodes = argc > 1 ? std::atol(argv[1]) : 40000;
  const long threads = argc > 2 ? std::atol(argv[2]) : 0;
  const long dense_max_nodes = argc > 3 ? std::atol(argv[3]) : 5000;
  const int grid_max_side = argc > 4 ? std::atoi(argv[4]) : 100;
  const long min_nodes = argc > 5 ? std::atol(argv[5]) : 0;
  print_header();
  std::unique_ptr<Solution> grid_sphere;
  for (int frequency : {16, 22, 32, 45, 63}) {  // 2,562 to 39,692 nodes
    const long nodes = 10L * frequency * frequency + 2;
    if (nodes > max_nodes) break;
    if (nodes < min_nodes) continue;
    const Row row{"sphere", true};
    const std::vector<TriangleSurface> mesh = {geodesic_sphere(kRadius, frequency)};
    if (nodes <= dense_max_nodes) run_case(row, mesh, "dense", threads);
    auto solution = run_case(row, mesh, "compressed", threads);
    if (frequency == 45) grid_sphere = std::move(solution);
  }
  print_growth("sphere");
  for (int segments : {24, 40, 56}) {
    const std::vector<TriangleSurface> mesh = caverns(segments);
    const std::size_t nodes = node_count(mesh);
    if (static_cast<long>(nodes) > max_nodes) break;
    if (static_cast<long>(nodes) < min_nodes) continue;
    const Row row{"caverns", false};
    if (static_cast<long>(nodes) <= dense_max_nodes) run_case(row, mesh, "dense", threads);
    run_case(row, mesh, "compressed", threads);
  }
  for (double spacing : {3.0, 2.0, 1.4, 1.0}) {  // 4,104 to 37,824 nodes
    const std::vector<TriangleSurface> mesh = stope_block(spacing);
    const std::size_t nodes = node_count(mesh);
    if (static_cast<long>(nodes) > max_nodes) break;
    if (static_cast<long>(nodes) < min_nodes) continue;
    const Row row{"stopes", false};
    std::unique_ptr<Solution> dense;
    if (static_cast<long>(nodes) <= dense_max_nodes) dense = run_case(row, mesh, "dense", threads);
    auto compressed = run_case(row, mesh, "compressed", threads);
    if (dense)
      std::printf(
          "  stopes %zu nodes: compressed against dense wall stresses: %.2e of the largest\n",
          nodes, wall_stress_difference(*dense, *compressed));
  }
  print_growth("stopes");
  // Two 2,562-node spheres (5,124 nodes), 12 m apart.
  const std::vector<TriangleSurface> pair = {geodesic_sphere(kRadius, 16, {-6.0 - kRadius, 0, 0}),
                                             geodesic_sphere(kRadius, 16, {6.0 + kRadius, 0, 0})};
  if (min_nodes <= 5124) {
    const Row row{"two-sphere", false};
    auto solution = run_case(row, pair, "compressed", threads);
    if (grid_max_side >= 50) grid_case(*solution, "the two-sphere model", 3.0 * 2 * kRadius, 50, 0);
  }
  if (grid_sphere) {
    for (int side : {50, 100})
      if (side <= grid_max_side)
        grid_case(*grid_sphere, "the sphere", 3.0 * kRadius, side, kRadius);
  }
  return 0;
}
