// adit-gui --orbit-bench N: once the model is open, analysed (with
// --analyse), its meshes and layers built and a few frames drawn, the
// viewport orbits a full turn in N frames. Each whole window frame is timed
// (events, layout, the viewport's scene, the window's ImGui drawing, swap
// and glFinish), the figures are printed and the program exits. The
// benchmark bench/render/gui_orbit.sh runs it under xvfb-run.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace adit::gui {

class Viewport;

class OrbitBench {
 public:
  explicit OrbitBench(int frames = 0) : frames_(frames) {}
  bool active() const { return frames_ > 0; }
  // At the top of each frame; ready: nothing left to load, solve or build.
  // Orbits the viewport's camera once timing has started.
  void before_frame(Viewport& viewport, bool ready);
  // At the end of each frame, after the swap and glFinish.
  void after_frame();
  bool done() const { return active() && int(times_ms_.size()) >= frames_; }
  // "gui orbit frame 1280x800 window, 970x620 viewport: mean ..., median ..., worst ..."
  std::string report(int window_width, int window_height, int view_width, int view_height) const;

 private:
  static constexpr int kSettleFrames = 5;
  int frames_ = 0;
  int settled_ = 0;
  bool timing_ = false;
  std::chrono::steady_clock::time_point started_;
  std::vector<double> times_ms_;
};

}  // namespace adit::gui
