#include "render/overlay.h"
#include "render/shapes.h"
#include "render/surface_mesh.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;

TEST_CASE("tick labels use as few decimals as resolve a step", "[overlay]") {
  CHECK(tick_labels(0.0f, 100.0f, 4) == std::vector<std::string>{"0", "25", "50", "75", "100"});
  CHECK(tick_labels(-1.0f, 1.0f, 4) ==
        std::vector<std::string>{"-1.0", "-0.5", "0.0", "0.5", "1.0"});
  CHECK(tick_labels(10.0f, 12.5f, 5) ==
        std::vector<std::string>{"10.0", "10.5", "11.0", "11.5", "12.0", "12.5"});
  CHECK(tick_labels(0.0f, 2e7f, 2).back() == "2e+07");
}

TEST_CASE("the colour bar lays out one band per interval inside the picture", "[overlay]") {
  Font font;
  Overlay overlay(font);
  ColourBar bar;
  bar.mapping = {ColourMapId::Viridis, 0.0f, 10.0f, 5};
  bar.title = "sigma1";
  bar.unit = "MPa";
  add_colour_bar(overlay, bar, 800, 600);
  REQUIRE_FALSE(overlay.vertices().empty());
  int band_quads = 0;
  const glm::vec3 first_band = colour_map(ColourMapId::Viridis).at(0.1f);
  for (std::size_t i = 0; i < overlay.vertices().size(); i += 6) {
    const OverlayVertex& v = overlay.vertices()[i];
    CHECK(v.position.x >= 0.0f);
    CHECK(v.position.x <= 800.0f);
    CHECK(v.position.y >= 0.0f);
    CHECK(v.position.y <= 600.0f);
    if (glm::vec3(v.colour) == first_band) ++band_quads;
  }
  CHECK(band_quads == 1);  // band 0 is drawn once, in the colour of its centre
}

// The scale bar: a round length near a fifth of the picture, drawn exactly
// that many pixels long, left of the colour bars and clear of the triad.
TEST_CASE("the scale bar is a round length drawn to scale", "[overlay]") {
  CHECK(scale_bar_length(0.01, 1000) == Approx(2.0));  // 2 m of 10 m across
  CHECK(scale_bar_length(0.5, 800) == Approx(100.0));  // 80 m wanted: 100 is nearer than 50
  CHECK(scale_bar_length(0.03, 1000) == Approx(5.0));  // 6 m wanted
  CHECK(scale_bar_length(2e-4, 640) == Approx(0.02));  // small models too
  CHECK(scale_bar_length(0.0, 640) == 0.0);
  for (double units_per_pixel : {0.013, 0.21, 7.7}) {
    Font font;
    Overlay overlay(font);
    add_scale_bar(overlay, units_per_pixel, 1000, 600);
    REQUIRE_FALSE(overlay.vertices().empty());
    // The bar's quarters: the white ones' extent in x is the length in pixels.
    float x0 = 1e9f, x1 = -1e9f;
    for (const OverlayVertex& v : overlay.vertices())
      if (v.colour.r > 0.9f && v.uv == font.white_uv() && v.position.y > 560) {
        x0 = std::min(x0, v.position.x);
        x1 = std::max(x1, v.position.x);
      }
    const double pixels = scale_bar_length(units_per_pixel, 1000) / units_per_pixel;
    // White quarters are the 1st and 3rd: from the start to 3/4 of the length.
    CHECK(x1 - x0 == Approx(0.75 * pixels).margin(0.5));
    CHECK(x0 > 150.0f);  // right of the axis triad
  }
}

TEST_CASE("box normals are the face normals, sphere normals are radial", "[surface_mesh]") {
  const RenderMesh box = surface_render_mesh(box_surface({0, 0, 0}, {1, 2, 3}));
  REQUIRE(box.positions.size() == 36);
  for (std::size_t i = 0; i < box.normals.size(); ++i) {
    const Vec3 n = box.normals[i];
    // Each normal is an axis direction (a crease of 90 degrees is kept sharp).
    CHECK(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z) == Approx(1.0));
  }
  const TriangleSurface sphere = uv_sphere({5, 5, 5}, 2.0, 16, 32);
  const RenderMesh smooth = surface_render_mesh(sphere);
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    const Vec3 radial = (1.0 / 2.0) * (smooth.positions[i] - Vec3{5, 5, 5});
    // Averaged facet normals of a 16 x 32 sphere lean at most a few degrees
    // from the true radial direction: cos(5 deg) = 0.996.
    CHECK(dot(radial, smooth.normals[i]) > 0.996);
  }
}

TEST_CASE("surface fields become vertex scalars, bad surfaces are named", "[surface_mesh]") {
  TriangleSurface s = box_surface({0, 0, 0}, {1, 1, 1});
  s.name = "stope";
  Field z{"z", FieldKind::Scalar, "m", {}};
  for (Vec3 v : s.vertices) z.values.push_back(v.z);
  s.point_fields.set(z);
  const RenderMesh m = surface_render_mesh(s, "z");
  REQUIRE(m.scalars.size() == m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    CHECK(m.scalars[i] == float(m.positions[i].z));
  CHECK_THROWS_WITH(surface_render_mesh(s, "sigma1"),
                    Catch::Contains("stope") && Catch::Contains("sigma1"));
  s.triangles.push_back({0, 1, 99});
  CHECK_THROWS_WITH(surface_render_mesh(s), Catch::Contains("vertex 99"));
}
