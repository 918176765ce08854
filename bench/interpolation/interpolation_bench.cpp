// bench_interpolation [POINTS] [GRID_N] [--no-scipy]: each interpolator plugin (loaded
// from the build's plugin folder, as `adit interpolate` does) fits POINTS
// (default 10,000) scattered samples of Franke's 3D function on [0,1]^3 and
// is evaluated on a GRID_N^3 (default 64^3) grid over the same box. Printed
// per method: fit and grid time, peak memory (the child process's maxrss
// growth; each method runs in its own fork), RMS error against the function.
// Then SciPy's RBFInterpolator (multiquadric, 50 neighbours, the same c) on
// the same points, if python3 with SciPy is there, and the time ratio.
// Single-threaded throughout; the machine's load average is printed too.
#include "core/plugins/plugin_registry.h"

#include <adit/interpolator.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

using adit::Vec3;

double franke3d(const Vec3& p) {
  const double x = 9 * p.x, y = 9 * p.y, z = 9 * p.z;
  return 0.75 * std::exp(-((x - 2) * (x - 2) + (y - 2) * (y - 2) + (z - 2) * (z - 2)) / 4) +
         0.75 * std::exp(-(x + 1) * (x + 1) / 49 - (y + 1) / 10 - (z + 1) / 10) +
         0.5 * std::exp(-((x - 7) * (x - 7) + (y - 3) * (y - 3) + (z - 5) * (z - 5)) / 4) -
         0.2 * std::exp(-(x - 4) * (x - 4) - (y - 7) * (y - 7) - (z - 5) * (z - 5));
}

std::vector<Vec3> scattered_points(std::size_t n) {
  std::uint64_t state = 2026;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / static_cast<double>(1ull << 53);
  };
  std::vector<Vec3> points(n);
  for (Vec3& p : points) {
    const double x = next(), y = next(), z = next();
    p = {x, y, z};
  }
  return points;
}

struct Figures {
  double fit_seconds = 0, grid_seconds = 0, rms = 0, peak_mb = 0;
  std::string error;
};

long maxrss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Fit and evaluate in a child process, so each method's memory is its own.
Figures measure(const std::string& id, const adit::ParamValues& params, const std::vector<Vec3>& points,
                const std::vector<double>& values, int n) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return {0, 0, 0, 0, "pipe failed"};
  std::fflush(stdout);  // or the child's exit prints what is buffered again
  const pid_t child = fork();
  if (child == 0) {
    close(pipe_fds[0]);
    char line[512];
    try {
      adit::core::PluginRegistry registry(adit::core::PluginRegistry::standard_folders());
      registry.rescan();
      const auto interpolator = registry.create<adit::Interpolator>(id);
      const long before = maxrss_kb();
      adit::SilentProgress progress;
      const auto start = std::chrono::steady_clock::now();
      const auto s = interpolator->fit(points, values, params, progress);
      const double fit_seconds = seconds_since(start);
      const auto grid_start = std::chrono::steady_clock::now();
      double sum = 0;
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const Vec3 p{i / (n - 1.0), j / (n - 1.0), k / (n - 1.0)};
            const double e = s->value(p) - franke3d(p);
            sum += e * e;
          }
      const double grid_seconds = seconds_since(grid_start);
      std::snprintf(line, sizeof line, "ok %.6f %.6f %.6e %.1f", fit_seconds, grid_seconds,
                    std::sqrt(sum / (static_cast<double>(n) * n * n)), (maxrss_kb() - before) / 1024.0);
    } catch (const std::exception& e) {
      std::snprintf(line, sizeof line, "error %s", e.what());
    }
    const ssize_t written = write(pipe_fds[1], line, std::strlen(line));
    (void)written;
    _exit(0);
  }
  close(pipe_fds[1]);
  std::string text;
  char buffer[512];
  for (ssize_t got; (got = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, got);
  close(pipe_fds[0]);
  waitpid(child, nullptr, 0);
  Figures f;
  if (text.rfind("ok ", 0) == 0)
    std::sscanf(text.c_str() + 3, "%lf %lf %lf %lf", &f.fit_seconds, &f.grid_seconds, &f.rms, &f.peak_mb);
  else
    f.error = text.empty() ? "the child process died" : text;
  return f;
}

double mean_nearest_spacing(const std::vector<Vec3>& points) {
  // Sorted along x, a short window suffices for uniformly scattered points.
  std::vector<Vec3> sorted = points;
  std::sort(sorted.begin(), sorted.end(), [](const Vec3& a, const Vec3& b) { return a.x < b.x; });
  double sum = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = i; j-- > 0 && sorted[i].x - sorted[j].x < best;) best = std::min(best, adit::distance(sorted[i], sorted[j]));
    for (std::size_t j = i + 1; j < sorted.size() && sorted[j].x - sorted[i].x < best; ++j)
      best = std::min(best, adit::distance(sorted[i], sorted[j]));
    sum += best;
  }
  return sum / static_cast<double>(points.size());
}

void print_row(const std::string& label, std::size_t points, const Figures& f) {
  if (!f.error.empty()) {
    std::printf("%-44s %6zu  failed: %s\n", label.c_str(), points, f.error.c_str());
    return;
  }
  std::printf("%-44s %6zu %9.3f %9.3f %9.3f %9.1f %11.3e\n", label.c_str(), points, f.fit_seconds, f.grid_seconds,
              f.fit_seconds + f.grid_seconds, f.peak_mb, f.rms);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
  const int n = argc > 2 ? std::atoi(argv[2]) : 64;
  const std::vector<Vec3> points = scattered_points(count);
  std::vector<double> values;
  for (const Vec3& p : points) values.push_back(franke3d(p));
  const double c = mean_nearest_spacing(points);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("interpolators: %zu scattered samples of Franke's 3D function on [0,1]^3 -> %d^3 grid "
              "(%d points)\nload average %.2f %.2f %.2f; single-threaded; mean nearest spacing %.4f\n\n",
              count, n, n * n * n, load[0], load[1], load[2], c);
  std::printf("%-44s %6s %9s %9s %9s %9s %11s\n", "method", "points", "fit s", "grid s", "total s", "peak MB",
              "RMS error");

  struct Run {
    std::string label, id;
    std::vector<std::pair<std::string, adit::ParamValue>> params;
    std::size_t points;  // the dense global methods take a subset
  };
  const std::size_t dense = std::min<std::size_t>(count, 2000);
  const std::vector<Run> runs = {
      {"Hardy multiquadric, local (100, default)", "adit.interpolator.hardy_multiquadric",
       {{"method", std::string("local")}}, count},
      {"Hardy multiquadric, local (50 neighbours)", "adit.interpolator.hardy_multiquadric",
       {{"method", std::string("local")}, {"neighbours", 50LL}}, count},
      {"Hardy multiquadric, global", "adit.interpolator.hardy_multiquadric", {{"method", std::string("global")}},
       dense},
      {"Shepard inverse distance (p 2, 32 nearest)", "adit.interpolator.inverse_distance", {}, count},
      {"modified quadratic Shepard (17, 32)", "adit.interpolator.quadratic_shepard", {}, count},
      {"polyharmonic spline r (global)", "adit.interpolator.polyharmonic_spline", {}, dense},
      {"Delaunay linear (TetGen)", "adit.interpolator.delaunay_linear", {}, count},
  };
  Figures local_mq;
  for (const Run& run : runs) {
    adit::ParamValues params;
    for (const auto& [name, value] : run.params) params.set(name, value);
    const std::vector<Vec3> subset(points.begin(), points.begin() + run.points);
    const std::vector<double> subset_values(values.begin(), values.begin() + run.points);
    const Figures f = measure(run.id, params, subset, subset_values, n);
    print_row(run.label, run.points, f);
    if (&run == &runs.front()) local_mq = f;
  }
  std::printf("(global methods on the first %zu points: one dense system of n^2 doubles, O(n^3) to solve)\n\n", dense);

  // SciPy on the same points, with epsilon = 1 / c (its multiquadric is -sqrt(1 + (eps r)^2)).
  const std::string csv = "/tmp/bench_interpolation_points_" + std::to_string(getpid()) + ".csv";
  {
    std::ofstream out(csv);
    char line[160];
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", points[i].x, points[i].y, points[i].z, values[i]);
      out << line;
    }
  }
  // Debian's python3 first: a python3 earlier in PATH (pyenv) may lack SciPy.
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (python.empty() && std::system((std::string(candidate) + " -c 'import scipy' > /dev/null 2>&1").c_str()) == 0)
      python = candidate;
  if (python.empty() || (argc > 3 && std::string(argv[3]) == "--no-scipy")) {
    std::printf("SciPy: skipped (%s)\n", python.empty() ? "no python3 with scipy; Debian: python3-scipy" : "--no-scipy");
    std::remove(csv.c_str());
    return 0;
  }
  std::fflush(stdout);
  const std::string command = python + " '" + SCIPY_SCRIPT + "' '" + csv + "' " + std::to_string(n) + " " +
                              std::to_string(1.0 / c);
  FILE* pipe = popen(command.c_str(), "r");
  double seconds = 0, rms = 0, peak = 0;
  const bool read = pipe && std::fscanf(pipe, "%lf %lf %lf", &seconds, &rms, &peak) == 3;
  if (pipe) pclose(pipe);
  std::remove(csv.c_str());
  if (!read) {
    std::printf("SciPy: the script failed\n");
    return 1;
  }
  std::printf("%-44s %6zu %9s %9s %9.3f %9.1f %11.3e\n", "SciPy RBFInterpolator multiquadric, 50 nbrs", count, "",
              "", seconds, peak, rms);
  if (local_mq.error.empty()) {
    const double ours = local_mq.fit_seconds + local_mq.grid_seconds;
    std::printf("\nlocal Hardy multiquadric vs SciPy: %.1fx faster (target >= 10x), RMS %.3e vs %.3e (%s)\n",
                seconds / ours, local_mq.rms, rms, local_mq.rms <= rms ? "equal or better" : "worse");
  }
  return 0;
}
