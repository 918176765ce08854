// Draws generated meshes through EGL surfaceless (no X display needed) and
// checks the picture: not blank, object roughly centred, colour bar there.
#include "picture_checks.h"

#include "render/gl_engine.h"
#include "render/offscreen_context.h"
#include "render/offscreen_render.h"
#include "render/scene.h"
#include "render/shapes.h"
#include "render/surface_mesh.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;
using adit::render::testing::coverage;
using adit::render::testing::Coverage;

namespace {

// A sphere with a scalar that varies with height, like a stress result.
Scene sphere_scene(Vec3 centre) {
  TriangleSurface sphere = uv_sphere(centre, 5.0, 24, 48);
  Field height{"height", FieldKind::Scalar, "m", {}};
  for (Vec3 v : sphere.vertices) height.values.push_back(v.z - centre.z);
  sphere.point_fields.set(height);
  Scene scene;
  SceneLayer& layer = scene.add_surface(sphere, "height");
  layer.style.scalars = {ColourMapId::Viridis, -5.0f, 5.0f, 10};
  scene.colour_bars = {ColourBar{layer.style.scalars, "height", "m"}};
  return scene;
}

}  // namespace

TEST_CASE("EGL surfaceless renders a centred, coloured sphere", "[egl]") {
  PictureOptions options;
  options.width = 640;
  options.height = 400;
  const Image image = render_picture(sphere_scene({0, 0, 0}), options);
  REQUIRE(image.width == 640);
  REQUIRE(image.height == 400);
  write_png(image, ADIT_BINARY_DIR "/tests/egl_sphere.png");

  // The sphere's bounding box fills 90% of the height, so the sphere itself
  // covers about pi/4 * 0.9^2 * 400^2 px (~25% of the picture); a third
  // of that is a safe lower bound, which a blank or clipped picture misses.
  // The left 75% of the picture holds the sphere; the colour bar is right.
  const Coverage c = coverage(image, 0, 0, image.width * 3 / 4, image.height);
  CHECK(c.fraction > 0.10);
  // Roughly centred: the view is centred on the sphere (x = 0.5 of the
  // whole width is 0.667 of the checked 3/4); the triad in the corner
  // pulls the mean a few percent.
  CHECK(c.centre_x * 4 / 3 == Approx(0.667).margin(0.08));
  CHECK(c.centre_y == Approx(0.5).margin(0.08));

  // Ten colour bands: the colour bar at the right shows both ends of viridis.
  bool dark_purple = false, yellow = false;
  for (int y = 0; y < image.height; ++y)
    for (int x = image.width * 3 / 4; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] > 60 && p[0] < 90 && p[1] < 40 && p[2] > 80 && p[2] < 130) dark_purple = true;
      if (p[0] > 180 && p[1] > 200 && p[2] < 90) yellow = true;  // viridis(0.95)
    }
  CHECK(dark_purple);
  CHECK(yellow);
}

TEST_CASE("EGL rendering is the same at mine coordinates", "[egl]") {
  // The engine subtracts the scene centre in double precision: a sphere at
  // (2e6, 6e6, -800) draws like one at the origin. Antialiasing differences
  // aside (a few edge pixels), the pictures agree.
  PictureOptions options;
  options.width = 320;
  options.height = 240;
  const Image near_origin = render_picture(sphere_scene({0, 0, 0}), options);
  const Image far_away = render_picture(sphere_scene({2.0e6, 6.0e6, -800.0}), options);
  REQUIRE(near_origin.rgba.size() == far_away.rgba.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < near_origin.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k)
      if (std::abs(near_origin.rgba[i + k] - far_away.rgba[i + k]) > 24) {
        ++differing;
        break;
      }
  CHECK(differing < near_origin.rgba.size() / 4 / 200);  // under 0.5% of pixels
}

TEST_CASE("the OpenGL engine reports bad meshes instead of drawing them", "[egl]") {
  auto context = create_egl_surfaceless_context();
  CHECK(context->kind() == "egl-surfaceless");
  GlEngine engine;
  CHECK(GlEngine::driver_description().find("/") != std::string::npos);
  RenderMesh bad;
  bad.positions = {{0, 0, 0}};
  bad.indices = {0, 0, 3};
  CHECK_FALSE(engine.upload_triangles(bad));
  const std::vector<std::string> errors = engine.take_errors();
  REQUIRE(errors.size() == 1);
  CHECK_THAT(errors[0], Catch::Contains("index 2 is 3"));
  CHECK(engine.take_errors().empty());
}

TEST_CASE("transparent, wireframe, lines and glyphs draw without GL errors", "[egl]") {
  Scene scene = sphere_scene({0, 0, 0});
  scene.layers[0].style.opacity = 0.5f;
  scene.layers[0].style.wireframe = true;
  SceneLayer& box = scene.add_surface(box_surface({-2, -2, -2}, {2, 2, 2}));
  box.style.colour = {0.8f, 0.4f, 0.3f};
  Polyline ring;
  for (int i = 0; i < 32; ++i)
    ring.points.push_back({7 * std::cos(i * 0.19635), 7 * std::sin(i * 0.19635), 0});
  ring.closed = true;
  scene.add_polylines({ring}, "ring");
  RenderGeometry glyphs;
  GlyphSet set;
  set.shape = surface_render_mesh(box_surface({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
  for (int i = 0; i < 5; ++i)
    set.instances.push_back({{-8.0 + 4 * i, 8, 0}, {Vec3{1, 0, 0}, Vec3{0, 2, 0}, Vec3{0, 0, 0.5}}, float(i)});
  glyphs.glyph_sets.push_back(set);
  glyphs.scalar_min = 0;
  glyphs.scalar_max = 4;
  scene.add_geometry(glyphs, "glyphs");

  PictureOptions options;
  options.width = 640;
  options.height = 400;
  options.view = ViewPreset::Plan;
  const Image image = render_picture(scene, options);  // throws on any GL error
  write_png(image, ADIT_BINARY_DIR "/tests/egl_mixed.png");
  // The half-transparent sphere blends with the background, so only the
  // ring, the box inside, the glyphs and the wire count: well over 3%.
  CHECK(coverage(image, 0, 0, image.width * 3 / 4, image.height).fraction > 0.03);
}

// Hidden from the default run (needs an X display); the render_glfw_hidden
// test runs it under xvfb-run.
TEST_CASE("a hidden GLFW window renders the same scene", "[.glfw]") {
  auto context = create_glfw_hidden_context();
  CHECK(context->kind() == "glfw-hidden");
  GlEngine engine;
  Image image;
  {
    Scene scene = sphere_scene({0, 0, 0});
    SceneRenderer renderer(engine);
    renderer.upload(scene);
    FrameSettings frame;
    frame.width = 320;
    frame.height = 240;
    frame.camera.fit(renderer.bounds(scene), 320.0f / 240.0f);
    renderer.draw(scene, frame);
    image = engine.read_pixels();
  }
  CHECK(engine.take_errors().empty());
  const Coverage c = coverage(image, 0, 0, image.width * 3 / 4, image.height);
  CHECK(c.fraction > 0.10);  // as in the EGL test: the sphere is ~25%
}
