#include "gui/orbit_bench.h"

#include "gui/viewport.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace adit::gui {

void OrbitBench::before_frame(Viewport& viewport, bool ready) {
  if (!active() || done()) return;
  timing_ = false;
  if (!ready) {
    settled_ = 0;
    return;
  }
  if (settled_ < kSettleFrames) {  // the layers are built on the first frames
    ++settled_;
    return;
  }
  viewport.orbit(2.0f * 3.14159265f / float(frames_), 0.0f);
  timing_ = true;
  started_ = std::chrono::steady_clock::now();
}

void OrbitBench::after_frame() {
  if (!timing_) return;
  times_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count());
  timing_ = false;
}

std::string OrbitBench::report(int window_width, int window_height, int view_width, int view_height) const {
  std::vector<double> sorted = times_ms_;
  std::sort(sorted.begin(), sorted.end());
  if (sorted.empty()) return "gui orbit frame: no frames timed";
  const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / double(sorted.size());
  char text[256];
  std::snprintf(text, sizeof text,
                "gui orbit frame    %dx%d window, %dx%d viewport: mean %6.1f ms, median %6.1f ms, worst %6.1f ms "
                "(%zu frames; target < 33 ms)",
                window_width, window_height, view_width, view_height, mean, sorted[sorted.size() / 2], sorted.back(),
                sorted.size());
  return text;
}

}  // namespace adit::gui
