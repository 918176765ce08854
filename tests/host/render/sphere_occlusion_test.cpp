// Which spheres SphereOcclusion leaves out (render/sphere_occlusion.h),
// without OpenGL: orthographic frames of one scene unit a pixel, so discs
// and footprints are known in pixels; and the screen rectangle of a
// sphere in perspective against the tangent cone from the eye.
#include "render/sphere_occlusion.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace adit::render;

namespace {

// 200 x 100 pixels; scene x, y = pixels from the middle; z towards the eye.
SphereFrame pixel_frame() {
  SphereFrame f;
  f.view = glm::mat4(1.0f);
  f.projection = glm::ortho(-100.0f, 100.0f, -50.0f, 50.0f, 1.0f, 100.0f);
  f.viewport = {200.0f, 100.0f};
  return f;
}

struct Sphere {
  float x, y, z, r, scalar;
};

std::vector<float> floats(std::initializer_list<Sphere> spheres) {
  std::vector<float> out;
  for (const Sphere& s : spheres) out.insert(out.end(), {s.x, s.y, s.z, s.r, s.scalar});
  return out;
}

// The scalars of the spheres drawn (each sphere's scalar is its number).
std::vector<float> shown_numbers(const std::vector<float>& shown) {
  std::vector<float> n;
  for (std::size_t i = 4; i < shown.size(); i += 5) n.push_back(shown[i]);
  return n;
}

}  // namespace

TEST_CASE("a plain point entirely behind a nearer one is left out, in input order",
          "[sphere_occlusion]") {
  SphereOcclusion occlusion;
  std::vector<float> shown, large;
  // Sphere 0 (radius 1 px) behind sphere 1 (radius 1.6 px) at the same
  // place; sphere 2 elsewhere.
  const std::vector<float> spheres =
      floats({{0.3f, 0.2f, -50, 1.0f, 0}, {0.3f, 0.2f, -10, 1.6f, 1}, {40, 0, -50, 1.0f, 2}});
  CHECK(occlusion.select(spheres, pixel_frame(), shown, large) == 1);
  CHECK(shown_numbers(shown) == std::vector<float>{1, 2});
  CHECK(large.empty());
  // Nearer the eye it is drawn (the other is too: it shows around it).
  const std::vector<float> in_front =
      floats({{0.3f, 0.2f, -5, 1.0f, 0}, {0.3f, 0.2f, -10, 1.6f, 1}});
  CHECK(occlusion.select(in_front, pixel_frame(), shown, large) == 0);
  CHECK(shown_numbers(shown) == std::vector<float>{0, 1});
}

TEST_CASE("a point that shows by a pixel beside the nearer one is kept", "[sphere_occlusion]") {
  SphereOcclusion occlusion;
  std::vector<float> shown, large;
  // Footprint radius 1.1 around x = 0.5 + 1; cover radius 1.5 around 0.5:
  // the pixel centre at x = 2.5 is 2.0 from the cover's centre.
  const std::vector<float> beside =
      floats({{1.5f, 0.5f, -50, 1.0f, 0}, {0.5f, 0.5f, -10, 1.6f, 1}});
  CHECK(occlusion.select(beside, pixel_frame(), shown, large) == 0);
  // Two nearer points side by side cover it together.
  const std::vector<float> covered =
      floats({{1.5f, 0.5f, -50, 1.0f, 0}, {0.5f, 0.5f, -10, 1.6f, 1}, {2.5f, 0.5f, -10, 1.6f, 2}});
  CHECK(occlusion.select(covered, pixel_frame(), shown, large) == 1);
  CHECK(shown_numbers(shown) == std::vector<float>{1, 2});
}

TEST_CASE("sprites, quads, points off the screen and a frame without occlusion are drawn as given",
          "[sphere_occlusion]") {
  SphereOcclusion occlusion;
  std::vector<float> shown, large;
  // A sprite (radius 5 px) behind a wall of nearer points is never left
  // out, and hides nothing itself; a point beyond the left edge is kept.
  std::vector<float> spheres = floats({{0, 0, -50, 5.0f, 0},
                                       {-20, 0, -50, 1.0f, 1},
                                       {-20, 0, -10, 6.0f, 3},
                                       {-100.4f, 0, -50, 1.0f, 4},
                                       {-100.4f, 0, -10, 1.9f, 5},
                                       {50, 0, -50, 20.0f, 6}});
  for (float x = -6; x <= 6; x += 1)
    for (float y = -6; y <= 6; y += 1) spheres.insert(spheres.end(), {x, y, -5, 1.9f, 100});
  CHECK(occlusion.select(spheres, pixel_frame(), shown, large) == 0);
  CHECK(shown.size() == spheres.size());
  // The quad (radius 20 px, from 0.9 of the 16 px limit) is listed for its pass.
  CHECK(shown_numbers(large) == std::vector<float>{6});

  SphereFrame off = pixel_frame();
  off.occlude = false;
  const std::vector<float> hidden =
      floats({{0.5f, 0.5f, -50, 1.0f, 0}, {0.5f, 0.5f, -10, 1.6f, 1}});
  CHECK(occlusion.select(hidden, off, shown, large) == 0);
  CHECK(shown.empty());  // the caller draws its own buffer
}

TEST_CASE("a sphere's screen rectangle in perspective is the tangent cone's from the eye",
          "[sphere_occlusion]") {
  const glm::mat4 projection = glm::perspective(0.8f, 1.6f, 1.0f, 1000.0f);
  const glm::vec2 viewport(1600.0f, 1000.0f);
  const float pixels_per_slope_y = 0.5f * viewport.y / std::tan(0.4f);
  const float pixels_per_slope_x = pixels_per_slope_y;  // square pixels
  for (const glm::vec3 c :
       {glm::vec3(0, 0, -100), glm::vec3(30, -20, -100), glm::vec3(-70, 40, -60)}) {
    const float r = 5.0f;
    const SphereOnScreen on = sphere_on_screen(c, r, projection, viewport);
    // The cone's edges in the x-z and y-z planes: angle of the centre
    // plus or minus asin(r / distance), as slopes.
    auto edges = [&](float a) {
      const float d = -c.z, centre = std::atan2(a, d), half = std::asin(r / std::hypot(a, d));
      return glm::vec2(std::tan(centre - half), std::tan(centre + half));
    };
    const glm::vec2 x = edges(c.x) * pixels_per_slope_x, y = edges(c.y) * pixels_per_slope_y;
    CHECK(on.centre.x == Approx(0.5f * viewport.x + 0.5f * (x[0] + x[1])).margin(1e-3));
    CHECK(on.centre.y == Approx(0.5f * viewport.y + 0.5f * (y[0] + y[1])).margin(1e-3));
    CHECK(on.radius == Approx(0.5f * std::max(x[1] - x[0], y[1] - y[0])).epsilon(1e-4));
    // The nearest point's depth: along the line of sight, r short of the centre.
    CHECK(on.depth == Approx(-c.z * (1.0f - r / glm::length(c))).epsilon(1e-5));
  }
  // The eye inside a sphere: not drawn.
  CHECK(sphere_on_screen({0, 0, -1}, 2.0f, projection, viewport).radius == 0.0f);
}
