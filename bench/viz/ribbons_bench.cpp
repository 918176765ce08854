// Speed of 100 stress trajectory ribbons through a 128^3 grid result
// (target from issue 5: under 200 ms).
#include "kirsch_grid.h"
#include "ribbon_visualizer.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>

using namespace adit;

int main() {
  const VisualInput input = bench::kirsch_input(128, nullptr);
  SilentProgress progress;
  // 100 ribbons through the Kirsch field, seeded on a north-south rake.
  const trajectory_ribbons::RibbonVisualizer ribbons;
  ParamValues params;
  params.set("start", std::string("20, -60, 0"));
  params.set("end", std::string("20, 60, 0"));
  params.set("count", 100LL);
  std::size_t segments = 0;
  // Thread CPU time as well as wall time: the machine may be shared.
  double best = 1e300, best_wall = 1e300;
  for (int run = 0; run < 3; ++run) {
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto t0 = std::chrono::steady_clock::now();
    segments = ribbons.build(input, params, progress).line_sets[0].indices.size() / 2;
    best_wall = std::min(best_wall, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    best = std::min(best, (c1.tv_sec - c0.tv_sec) * 1e3 + (c1.tv_nsec - c0.tv_nsec) * 1e-6);
  }
  std::printf("100 stress ribbons on 128^3: %.1f ms CPU (%.1f ms wall), %zu steps in all (target < 200 ms)\n", best,
              best_wall, segments);
  return 0;
}
