// The viewport's samples per pixel: full for a still view, reduced while
// the camera, the picture size or the scene changes, full again on the
// first frame after the motion stops.
#include "gui/motion_quality.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

using adit::gui::MotionQuality;

namespace {

glm::mat4 looking_from(float x) {
  return glm::lookAt(glm::vec3(x, -10.0f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 0, 1));
}

}  // namespace

TEST_CASE("moving frames draw at the reduced count, still ones at the full count",
          "[gui][motion]") {
  MotionQuality quality(4, 1);
  CHECK(quality.samples_for(looking_from(0), 970, 620, true) == 4);  // the first frame is still
  CHECK_FALSE(quality.refine_pending());
  CHECK(quality.samples_for(looking_from(0), 970, 620, false) == 4);
  CHECK(quality.samples_for(looking_from(1), 970, 620, false) == 1);  // orbiting
  CHECK(quality.refine_pending());
  CHECK(quality.samples_for(looking_from(2), 970, 620, false) == 1);
  CHECK(quality.samples_for(looking_from(2), 970, 620, false) == 4);  // stopped: refined
  CHECK_FALSE(quality.refine_pending());
  CHECK(quality.samples_for(looking_from(2), 1000, 620, false) == 1);  // window resized
  CHECK(quality.samples_for(looking_from(2), 1000, 620, true) == 1);   // plane slider sweeping
  CHECK(quality.samples_for(looking_from(2), 1000, 620, false) == 4);
}

TEST_CASE("smooth while moving keeps the full count", "[gui][motion]") {
  MotionQuality quality(4, 1);
  quality.set_smooth_while_moving(true);
  quality.samples_for(looking_from(0), 640, 480, false);
  CHECK(quality.samples_for(looking_from(1), 640, 480, false) == 4);
  CHECK_FALSE(quality.refine_pending());
  quality.set_smooth_while_moving(false);
  CHECK(quality.samples_for(looking_from(2), 640, 480, false) == 1);
}
