// Builds a model of 157 icospheres (level 3, 1280 triangles each: 200,960
// triangles) on a grid, a pair of them overlapping, and times the checks.
// Usage: meshcheck_bench [copies]
#include "meshcheck/mesh_check.h"
#include "surface_reader.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

using namespace adit;

int main(int argc, char** argv) {
  const int copies = argc > 1 ? std::atoi(argv[1]) : 157;
  SilentProgress progress;
  const TriangleSurface sphere =
      surface_io::read_surface_file(std::string(ADIT_SOURCE_DIR) + "/assets/examples/surfaces/icosphere_3.obj",
                                    viz::AxisMapping(), progress)
          .surfaces.at(0);
  std::vector<TriangleSurface> model;
  std::size_t triangles = 0;
  for (int i = 0; i < copies; ++i) {
    TriangleSurface s = sphere;
    // 6 x 6 x n grid at a mine-scale offset, spacing 2.5 radii; the last
    // sphere is moved into its neighbour so the check has something to find
    const Vec3 offset{478000.0 + 2.5 * (i % 6), 6772000.0 + 2.5 * ((i / 6) % 6), -500.0 + 2.5 * (i / 36)};
    const Vec3 shift = i == copies - 1 ? Vec3{0.11, -1.3, 0.07} : Vec3{0, 0, 0};
    for (Vec3& v : s.vertices) v = v + offset + shift;
    s.name = "sphere " + std::to_string(i);
    triangles += s.triangles.size();
    model.push_back(std::move(s));
  }
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };

  core::MeshCheckOptions no_intersections;
  no_intersections.check_intersections = false;
  // CPU time too: on a shared machine the wall time also measures the
  // other processes (the intersection test uses two threads)
  const std::clock_t c0 = std::clock();
  auto t0 = clock::now();
  auto topology = core::check_mesh(model, no_intersections);
  auto t1 = clock::now();
  const std::clock_t c1 = std::clock();
  auto full = core::check_mesh(model);
  auto t2 = clock::now();
  const std::clock_t c2 = std::clock();
  const double intersections = seconds(t1, t2) - seconds(t0, t1);
  const double cpu = double(c2 - c1 - (c1 - c0)) / CLOCKS_PER_SEC;
  std::printf("model: %d surfaces, %zu triangles, %zu nodes\n", copies, triangles, topology.node_count);
  std::printf("topology + quality + duplicates: %.3f s\n", seconds(t0, t1));
  std::printf("full check (with intersections): %.3f s\n", seconds(t1, t2));
  std::printf("intersection test alone (difference): %.3f s wall, %.3f s CPU  (target < 2 s)\n", intersections, cpu);
  std::printf("intersecting pairs found: %zu (expected > 0: one sphere overlaps its neighbour)\n",
              full.intersecting_pair_count);
  return full.intersecting_pair_count > 0 ? 0 : 1;
}
