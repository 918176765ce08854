#include "gui/motion_quality.h"

namespace adit::gui {

FramePlan MotionQuality::plan(const glm::mat4& view, int width, int height, bool scene_changed) {
  const bool same_view = view == last_view_ && width == last_width_ && height == last_height_;
  // The first frame has nothing to move from: it is a still view.
  const bool moving =
      have_last_ && (!same_view || scene_changed) && !smooth_while_moving_ && moving_ < still_;
  FramePlan plan;
  plan.samples = moving ? moving_ : still_;
  plan.redraw = !have_last_ || !same_view || scene_changed || plan.samples != last_samples_;
  have_last_ = true;
  last_view_ = view;
  last_width_ = width;
  last_height_ = height;
  last_samples_ = plan.samples;
  refine_pending_ = moving;
  return plan;
}

}  // namespace adit::gui
