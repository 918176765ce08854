// Samples per pixel for each viewport frame, and whether it needs drawing
// at all. While the view moves (the camera, the picture size or the scene
// changed since the last frame) a software renderer draws at one sample,
// which takes under half the time of four on llvmpipe (bench_render); the
// first frame after the motion stops is drawn again at the full count, so
// what stays on screen is smooth. A frame identical to the last one drawn
// (the mouse moving over a menu, the idle timer) reuses its picture. On a
// GPU, or with "smooth while moving" on, every frame gets the full count.
#pragma once

#include <glm/mat4x4.hpp>

namespace adit::gui {

struct FramePlan {
  int samples = 4;
  bool redraw = true;  // false: the last picture shows this frame already
};

class MotionQuality {
 public:
  // still: samples of a still view; moving: while the view moves.
  MotionQuality(int still, int moving) : still_(still), moving_(moving) {}

  // The plan for the frame about to be shown with this view matrix and
  // picture size; scene_changed: the scene was rebuilt for this frame.
  FramePlan plan(const glm::mat4& view, int width, int height, bool scene_changed);
  // The last frame was drawn at the reduced count: draw another one soon.
  bool refine_pending() const { return refine_pending_; }
  // The next frame is drawn whatever it shows (a new GL context, say).
  void invalidate() { have_last_ = false; }

  void set_smooth_while_moving(bool on) { smooth_while_moving_ = on; }
  bool smooth_while_moving() const { return smooth_while_moving_; }

 private:
  int still_, moving_;
  bool smooth_while_moving_ = false;
  bool have_last_ = false, refine_pending_ = false;
  glm::mat4 last_view_{1.0f};
  int last_width_ = 0, last_height_ = 0, last_samples_ = 0;
};

}  // namespace adit::gui
