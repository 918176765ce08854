#include "gui/motion_quality.h"

namespace adit::gui {

int MotionQuality::samples_for(const glm::mat4& view, int width, int height, bool scene_changed) {
  // The first frame has nothing to move from: it is a still view.
  const bool moved =
      have_last_ && (view != last_view_ || width != last_width_ || height != last_height_);
  const bool moving =
      (moved || (have_last_ && scene_changed)) && !smooth_while_moving_ && moving_ < still_;
  have_last_ = true;
  last_view_ = view;
  last_width_ = width;
  last_height_ = height;
  refine_pending_ = moving;
  return moving ? moving_ : still_;
}

}  // namespace adit::gui
