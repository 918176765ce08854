#include "render/camera.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

using namespace adit::render;

namespace {

// Clip-space check of the 8 corners: inside means |x|, |y| <= w and z in [-w, w].
bool box_in_view(const Camera& camera, const Bounds& box, float aspect) {
  const glm::mat4 m = camera.projection_matrix(aspect, box) * camera.view_matrix();
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                           i & 4 ? box.max.z : box.min.z);
    const glm::vec4 clip = m * glm::vec4(corner, 1.0f);
    if (clip.w <= 0 || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w ||
        std::abs(clip.z) > clip.w)
      return false;
  }
  return true;
}

// Largest |ndc| of the corners: the fit should also fill a good part of the view.
float extent_in_view(const Camera& camera, const Bounds& box, float aspect) {
  const glm::mat4 m = camera.projection_matrix(aspect, box) * camera.view_matrix();
  float extent = 0;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                           i & 4 ? box.max.z : box.min.z);
    const glm::vec4 clip = m * glm::vec4(corner, 1.0f);
    extent = std::max({extent, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
  }
  return extent;
}

void check_vec(glm::vec3 actual, glm::vec3 expected) {
  // Directions come from quaternions in float: 1e-5 is a few ulps of 1.
  CHECK(actual.x == Approx(expected.x).margin(1e-5));
  CHECK(actual.y == Approx(expected.y).margin(1e-5));
  CHECK(actual.z == Approx(expected.z).margin(1e-5));
}

}  // namespace

TEST_CASE("fit puts the whole bounding box in view", "[camera]") {
  const Bounds boxes[] = {
      {{-1, -1, -1}, {1, 1, 1}},
      {{0, 0, 0}, {100, 2, 3}},        // long and thin along x
      {{-5, 20, -300}, {5, 22, -10}},  // tall shaft
      {{1e3f, 2e3f, -50}, {1.2e3f, 2.5e3f, 0}},
  };
  for (const Bounds& box : boxes)
    for (ViewPreset view : all_views())
      for (float aspect : {0.5f, 1.0f, 1.6f, 3.0f}) {
        Camera camera;
        camera.set_view(view);
        camera.fit(box, aspect);
        INFO("view " << view_name(view) << " aspect " << aspect);
        CHECK(box_in_view(camera, box, aspect));
        // The fit leaves a margin but does not leave the object small.
        CHECK(extent_in_view(camera, box, aspect) > 0.6f);
        check_vec(camera.target(), box.centre());
      }
}

TEST_CASE("view presets look along the named axes", "[camera]") {
  Camera camera;
  camera.set_view(ViewPreset::Plan);
  check_vec(camera.forward(), {0, 0, -1});
  check_vec(camera.up(), {0, 1, 0});  // north up the screen
  check_vec(camera.right(), {1, 0, 0});  // east to the right
  camera.set_view(ViewPreset::North);
  check_vec(camera.forward(), {0, 1, 0});
  check_vec(camera.up(), {0, 0, 1});
  camera.set_view(ViewPreset::East);
  check_vec(camera.forward(), {1, 0, 0});
  camera.set_view(ViewPreset::South);
  check_vec(camera.forward(), {0, -1, 0});
  camera.set_view(ViewPreset::West);
  check_vec(camera.forward(), {-1, 0, 0});
  camera.set_view(ViewPreset::Iso);
  // From the south-west, looking north-east and down.
  CHECK(camera.forward().x > 0.4f);
  CHECK(camera.forward().y > 0.4f);
  CHECK(camera.forward().z < -0.3f);
  CHECK(camera.up().z > 0.5f);
}

TEST_CASE("presets follow a model whose axes are not east, north, up", "[camera]") {
  // x = north, y = east, z = down (a common mine grid).
  AxisFrame axes;
  axes.north = {1, 0, 0};
  axes.east = {0, 1, 0};
  axes.up = {0, 0, -1};
  Camera camera;
  camera.set_axes(axes);
  camera.set_view(ViewPreset::Plan);
  check_vec(camera.forward(), {0, 0, 1});  // looking down is +z here
  check_vec(camera.up(), {1, 0, 0});       // north up the screen
  check_vec(camera.right(), {0, 1, 0});    // east to the right
  camera.set_view(ViewPreset::East);
  check_vec(camera.forward(), {0, 1, 0});
  check_vec(camera.up(), {0, 0, -1});
}

TEST_CASE("orbit, pan and zoom move the camera as described", "[camera]") {
  Camera camera;
  camera.fit({{-1, -1, -1}, {1, 1, 1}}, 1.0f);
  const float distance = camera.distance();
  const glm::vec3 target = camera.target();

  camera.orbit(0.7f, 0.2f);
  CHECK(camera.distance() == Approx(distance));
  CHECK(glm::length(camera.target() - target) == Approx(0.0f).margin(1e-6));
  CHECK(glm::length(camera.eye() - target) == Approx(distance).epsilon(1e-5));
  // Turntable: the screen's right axis stays horizontal.
  CHECK(camera.right().z == Approx(0.0f).margin(1e-5));

  // A quarter turn of yaw from the east view looks north.
  camera.set_view(ViewPreset::East);
  camera.orbit(-glm::radians(90.0f), 0.0f);
  check_vec(camera.forward(), {0, 1, 0});

  // Pitch never tips over the pole.
  camera.set_view(ViewPreset::North);
  for (int i = 0; i < 20; ++i) camera.orbit(0.0f, 0.3f);
  CHECK(camera.up().z > 0.0f);

  const glm::vec3 before = camera.target();
  camera.pan(0.1f, 0.0f);
  const glm::vec3 moved = camera.target() - before;
  CHECK(glm::dot(moved, camera.forward()) == Approx(0.0f).margin(1e-5));
  CHECK(glm::length(moved) > 0.0f);

  camera.zoom(2.0f);
  CHECK(camera.distance() == Approx(distance / 2.0f));
  camera.zoom(-1.0f);  // ignored
  CHECK(camera.distance() == Approx(distance / 2.0f));
}

TEST_CASE("view names parse", "[camera]") {
  for (ViewPreset v : all_views()) CHECK(parse_view(view_name(v)) == v);
  CHECK(parse_view("PLAN") == ViewPreset::Plan);
  CHECK_FALSE(parse_view("diagonal").has_value());
}

// Plan and section views are orthographic: a point's place on the screen
// does not depend on its depth, so a 10 m pillar reads 10 m at the front
// and at the back. Iso stays perspective.
TEST_CASE("plan and section views are orthographic, iso perspective", "[camera]") {
  const Bounds box{{-10, -10, -10}, {10, 10, 10}};
  const float aspect = 1.6f;
  auto ndc = [&](const Camera& camera, glm::vec3 p) {
    const glm::vec4 clip = camera.projection_matrix(aspect, box) * camera.view_matrix() * glm::vec4(p, 1.0f);
    return glm::vec2(clip.x / clip.w, clip.y / clip.w);
  };
  for (ViewPreset view : all_views()) {
    INFO(view_name(view));
    Camera camera;
    camera.set_view(view);
    camera.fit(box, aspect);
    CHECK(camera.orthographic() == (view != ViewPreset::Iso));
    // Two points on one line of sight, 15 m apart in depth.
    const glm::vec3 side = 4.0f * camera.right() + 3.0f * camera.up();
    const glm::vec2 near_point = ndc(camera, side - 7.5f * camera.forward());
    const glm::vec2 far_point = ndc(camera, side + 7.5f * camera.forward());
    if (camera.orthographic()) {
      CHECK(near_point.x == Approx(far_point.x).margin(1e-5));
      CHECK(near_point.y == Approx(far_point.y).margin(1e-5));
      // The scale: half the view's height is half_height() scene units.
      CHECK(near_point.y == Approx(3.0f / camera.half_height()).epsilon(1e-4));
    } else {
      CHECK(std::abs(near_point.x) > std::abs(far_point.x) * 1.05f);  // nearer looks bigger
    }
  }
  // The projection can be switched either way, keeping the direction.
  Camera camera;
  camera.set_view(ViewPreset::Plan);
  camera.set_projection(Projection::Perspective);
  CHECK_FALSE(camera.orthographic());
  check_vec(camera.forward(), {0, 0, -1});
}

TEST_CASE("look_along views a plane straight on, orthographic", "[camera]") {
  Camera camera;
  const glm::vec3 normal = glm::normalize(glm::vec3(1, 1, 0));  // a plane striking north-west
  camera.look_along(-normal);
  CHECK(camera.orthographic());
  check_vec(camera.forward(), -normal);
  check_vec(camera.up(), {0, 0, 1});  // the horizon stays level
  camera.look_along({0, 0, -5});      // straight down: north up the screen, as the plan view
  check_vec(camera.up(), {0, 1, 0});
  const glm::vec3 before = camera.forward();
  camera.look_along({0, 0, 0});  // no direction: nothing changes
  check_vec(camera.forward(), before);
}
