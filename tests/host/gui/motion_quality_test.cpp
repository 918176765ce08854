// The viewport's frame plan: full samples for a still view, reduced while
// the camera, the picture size or the scene changes, full again on the
// first frame after the motion stops; an unchanged frame is not redrawn.
#include "gui/motion_quality.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

using adit::gui::FramePlan;
using adit::gui::MotionQuality;

namespace {

glm::mat4 looking_from(float x) {
  return glm::lookAt(glm::vec3(x, -10.0f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 0, 1));
}

void check_plan(FramePlan plan, int samples, bool redraw) {
  CHECK(plan.samples == samples);
  CHECK(plan.redraw == redraw);
}

}  // namespace

TEST_CASE("moving frames draw at the reduced count, still ones at the full count",
          "[gui][motion]") {
  MotionQuality quality(4, 1);
  check_plan(quality.plan(looking_from(0), 970, 620, true), 4, true);  // the first frame is still
  CHECK_FALSE(quality.refine_pending());
  check_plan(quality.plan(looking_from(0), 970, 620, false), 4, false);  // nothing changed
  check_plan(quality.plan(looking_from(1), 970, 620, false), 1, true);   // orbiting
  CHECK(quality.refine_pending());
  check_plan(quality.plan(looking_from(2), 970, 620, false), 1, true);
  check_plan(quality.plan(looking_from(2), 970, 620, false), 4, true);  // stopped: refined
  CHECK_FALSE(quality.refine_pending());
  check_plan(quality.plan(looking_from(2), 970, 620, false), 4, false);
  check_plan(quality.plan(looking_from(2), 1000, 620, false), 1, true);  // window resized
  check_plan(quality.plan(looking_from(2), 1000, 620, true), 1, true);   // plane slider sweeping
  check_plan(quality.plan(looking_from(2), 1000, 620, false), 4, true);
  quality.invalidate();  // a new GL context: drawn, as a still view
  check_plan(quality.plan(looking_from(2), 1000, 620, false), 4, true);
}

TEST_CASE("smooth while moving keeps the full count", "[gui][motion]") {
  MotionQuality quality(4, 1);
  quality.set_smooth_while_moving(true);
  quality.plan(looking_from(0), 640, 480, false);
  check_plan(quality.plan(looking_from(1), 640, 480, false), 4, true);
  CHECK_FALSE(quality.refine_pending());
  check_plan(quality.plan(looking_from(1), 640, 480, true), 4, true);  // a scene change is drawn
  quality.set_smooth_while_moving(false);
  check_plan(quality.plan(looking_from(2), 640, 480, false), 1, true);
}
