// Speed of 100 stress trajectory ribbons through a 128^3 grid result
// (target from issue 5: under 200 ms).
#include "kirsch_grid.h"
#include "ribbon_visualizer.h"

#include <algorithm>
#include <chrono>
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
  const double ribbon_ms = [&] {
    double best = 1e300;
    for (int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      segments = ribbons.build(input, params, progress).line_sets[0].indices.size() / 2;
      best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
  }();
  std::printf("100 stress ribbons on 128^3: %.1f ms, %zu steps in all (target < 200 ms)\n", ribbon_ms, segments);
  return 0;
}
