// Speed of the visualizers on a 128^3 grid (targets from issue 5):
//   marching cubes, single-threaded        < 100 ms
//   cutting-plane refresh                  < 5 ms
// (the ribbons are timed by ribbons_bench.cpp) and, when Debian's python3-vtk9 is installed (not a CI dependency), VTK's
// vtkFlyingEdges3D on the same volume and the ratio of the two times.
#include "cutting_plane_visualizer.h"
#include "isosurface.h"
#include "kirsch_grid.h"

#include <adit/viz/stored_scalar.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <malloc.h>
#include <string>
#include <vector>

using namespace adit;

namespace {

constexpr int kN = 128;

// CPU time of this thread: on a shared, loaded machine wall-clock time
// measures the neighbours as much as the code.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Best of `runs` in thread CPU time; wall-clock best in `wall`.
double best_ms(int runs, const std::function<void()>& work, double* wall = nullptr) {
  double best = 1e300, best_wall = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    work();
    best = std::min(best, thread_cpu_ms() - c0);
    best_wall = std::min(best_wall, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (wall) *wall = best_wall;
  return best;
}

// A wavy blob: a sphere of radius 0.35 of the box with ripples, so the
// surface has many saddles and about 10^5 triangles at 128^3.
double blob(double x, double y, double z) {
  const double r = std::sqrt(x * x + y * y + z * z);
  return r - 0.35 - 0.04 * std::sin(9 * x) * std::sin(9 * y) * std::sin(9 * z);
}

// VTK's flying edges on the same volume, via python3-vtk9 if present.
bool time_flying_edges(const std::vector<float>& volume, double& ms, long& triangles) {
  if (std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") != 0) return false;
  const std::string raw = "/tmp/adit_bench_viz_volume.raw";
  std::ofstream(raw, std::ios::binary).write(reinterpret_cast<const char*>(volume.data()),
                                             static_cast<std::streamsize>(volume.size() * sizeof(float)));
  const std::string command = std::string("/usr/bin/python3 ") + ADIT_SOURCE_DIR + "/bench/viz/flying_edges.py " + raw +
                              " " + std::to_string(kN) + " " + std::to_string(kN) + " " + std::to_string(kN) + " 0";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return false;
  const bool ok = std::fscanf(pipe, "%lf %ld", &ms, &triangles) == 2;
  pclose(pipe);
  std::remove(raw.c_str());
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  // "bench_viz planes [WORD]": only the cutting planes whose label or
  // orientation contains WORD (for profiling).
  const bool planes_only = argc > 1 && std::string(argv[1]) == "planes";
  const std::string only = argc > 2 ? argv[2] : "";
  const double h = 1.0 / (kN - 1);
  std::vector<double> values(static_cast<std::size_t>(kN) * kN * kN);
  std::vector<float> as_float(values.size());
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const std::size_t n = i + kN * (j + static_cast<std::size_t>(kN) * k);
        values[n] = blob(i * h - 0.5, j * h - 0.5, k * h - 0.5);
        as_float[n] = static_cast<float>(values[n]);
      }
  marching_cubes::ScalarVolume volume;
  volume.dims = {kN, kN, kN};
  volume.spacing = {h, h, h};
  volume.values = values.data();
  SilentProgress progress;
  std::size_t triangles = 0;
  double mc_wall = 0;
  if (!planes_only) {
  const double mc_ms = best_ms(5, [&] { triangles = marching_cubes::extract_isosurface(volume, 0.0, progress).indices.size() / 3; }, &mc_wall);
  std::printf("marching cubes 128^3 (single thread): %.1f ms CPU (%.1f ms wall), %zu triangles (target < 100 ms)\n",
              mc_ms, mc_wall, triangles);
  double vtk_ms = 0;
  long vtk_triangles = 0;
  if (time_flying_edges(as_float, vtk_ms, vtk_triangles))
    std::printf("VTK vtkFlyingEdges3D, same volume (sequential): %.1f ms wall, %ld triangles; ours / VTK (wall) = %.2f\n",
                vtk_ms, vtk_triangles, mc_wall / vtk_ms);
  else
    std::printf("VTK flying edges: python3-vtk9 not available (apt-get install python3-vtk9), no ratio\n");
  }

  // Cutting planes on a 128^3 grid result of a scalar and of sigma1: the
  // latter derived per sample, and stored once per dataset as the desktop's
  // layer builder does (viz::store_derived_scalar), which is the refresh a
  // slider sweep pays for.
  const VisualInput input = bench::kirsch_input(kN, &values);
  VisualInput stored = input;
  Grid3D& stored_grid = stored.grids.front();
  const double store_ms = best_ms(1, [&] {
    viz::store_derived_scalar(stored_grid.fields, "sigma1", stored_grid.point_count());
  });
  std::printf("sigma1 stored once for the 128^3 grid: %.1f ms CPU (per dataset, not per refresh)\n", store_ms);
  const cutting_plane::CuttingPlaneVisualizer planes;
  struct Case {
    const char* label;
    const char* field;
    const VisualInput* input;
  };
  const Case cases[] = {{"value", "value", &input},
                        {"sigma1 derived per sample", "sigma1", &input},
                        {"sigma1 stored", "sigma1", &stored}};
  // Each case twice: with glibc's default trimming, which hands the freed
  // geometry of one refresh back to the kernel so the next one first-touches
  // fresh pages (costly in this VM), and with the heap kept (mallopt), as a
  // long-running desktop can choose. The first pass of each warms up.
  for (bool keep_heap : {false, true}) {
    if (keep_heap) {
      mallopt(M_TRIM_THRESHOLD, 1 << 30);
      mallopt(M_MMAP_THRESHOLD, 1 << 30);
    }
    for (int pass = 0; pass < 2; ++pass)
      for (const Case& c : cases) {
        for (const char* orientation : {"plan", "normal"}) {
          if (!only.empty() && (std::string(c.label) + " " + orientation).find(only) == std::string::npos) continue;
          ParamValues params;
          params.set("field", std::string(c.field));
          params.set("orientation", std::string(orientation));
          params.set("normal_x", 1.0);
          params.set("normal_y", 0.5);
          params.set("normal_z", 0.3);
          params.set("positions", std::string("3.3"));
          std::size_t plane_triangles = 0;
          double wall = 0;
          const double ms = best_ms(10, [&] { plane_triangles = planes.build(*c.input, params, progress).triangle_meshes[0].indices.size() / 3; }, &wall);
          if (pass == 1)
            std::printf("cutting plane 128^3, %s, %s, %s: %.2f ms CPU (%.2f ms wall), %zu triangles (target < 5 ms)\n",
                        c.label, std::string(orientation) == "plan" ? "plan" : "oblique",
                        keep_heap ? "heap kept" : "default malloc", ms, wall, plane_triangles);
        }
      }
  }

  return 0;
}
