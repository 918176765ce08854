#include "render/colour_bars.h"
#include "render/mock_engine.h"
#include "render/scene.h"
#include "render/shapes.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::render;

namespace {

RenderMesh triangle_at(double x) {
  RenderMesh m;
  m.positions = {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}};
  m.indices = {0, 1, 2};
  return m;
}

}  // namespace

TEST_CASE("the mock records uploads and the frame's draw list", "[mock_engine]") {
  MockEngine engine;
  const MeshId a = engine.upload_triangles(triangle_at(0));
  RenderMesh lines;
  lines.positions = {{0, 0, 0}, {0, 0, 5}};
  lines.indices = {0, 1};
  const MeshId b = engine.upload_lines(lines);
  REQUIRE(engine.meshes().size() == 2);
  CHECK(engine.meshes().at(a.value).primitives == 1);
  CHECK(engine.meshes().at(b.value).kind == MockEngine::MeshKind::Lines);

  FrameSettings frame;
  engine.begin_frame(frame);
  DrawStyle style;
  style.use_scalars = false;
  engine.draw(a, style);
  engine.draw(b, style);
  engine.draw_axis_triad({});
  engine.end_frame();
  REQUIRE(engine.last_frame().size() == 3);
  CHECK(engine.last_frame()[0].mesh == a);
  CHECK(engine.last_frame()[2].kind == MockEngine::CallKind::AxisTriad);
  CHECK(engine.frames_finished() == 1);
}

TEST_CASE("transparent meshes are drawn after opaque ones, far to near", "[mock_engine]") {
  MockEngine engine;
  const MeshId near_glass = engine.upload_triangles(triangle_at(-10));
  const MeshId far_glass = engine.upload_triangles(triangle_at(10));
  const MeshId rock = engine.upload_triangles(triangle_at(0));
  FrameSettings frame;
  frame.camera.set_view(ViewPreset::East);  // looking along +x: x = 10 is farther
  engine.begin_frame(frame);
  DrawStyle glass;
  glass.use_scalars = false;
  glass.opacity = 0.4f;
  DrawStyle solid = glass;
  solid.opacity = 1.0f;
  engine.draw(near_glass, glass);
  engine.draw(far_glass, glass);
  engine.draw(rock, solid);
  engine.end_frame();
  const auto& calls = engine.last_frame();
  REQUIRE(calls.size() == 3);
  CHECK(calls[0].mesh == rock);
  CHECK(calls[1].mesh == far_glass);
  CHECK(calls[2].mesh == near_glass);
}

TEST_CASE("the mock throws on bad calls instead of showing them", "[mock_engine]") {
  MockEngine engine;
  RenderMesh bad = triangle_at(0);
  bad.indices = {0, 1, 7};
  CHECK_THROWS_WITH(engine.upload_triangles(bad), Catch::Contains("index 2 is 7"));
  RenderMesh odd = triangle_at(0);
  odd.indices = {0, 1};
  CHECK_THROWS_WITH(engine.upload_triangles(odd), Catch::Contains("not a multiple of 3"));
  RenderMesh scalars = triangle_at(0);
  scalars.scalars = {1.0f};
  CHECK_THROWS_WITH(engine.upload_triangles(scalars), Catch::Contains("1 scalars for 3 vertices"));

  const MeshId ok = engine.upload_triangles(triangle_at(0));
  CHECK_THROWS_AS(engine.draw(ok, {}), Error);  // outside a frame
  engine.begin_frame({});
  DrawStyle empty_range;
  empty_range.scalars.min = empty_range.scalars.max = 2.0f;
  CHECK_THROWS_WITH(engine.draw(ok, empty_range), Catch::Contains("range"));
  CHECK_THROWS_WITH(engine.draw(MeshId{999}, {}), Catch::Contains("no mesh 999"));
  engine.end_frame();
  engine.release(ok);
  CHECK_THROWS_AS(engine.release(ok), Error);
}

TEST_CASE("a scene at mine coordinates keeps float precision", "[mock_engine][scene]") {
  // A 10 m sphere 2,000 km from the origin: in float the coordinates would
  // be quantised to 0.25 m; relative to the scene centre they are exact to
  // about 1e-6 m.
  const Vec3 centre{2.0e6, 6.0e6, -800.0};
  Scene scene;
  scene.add_surface(uv_sphere(centre, 10.0, 12, 24));
  MockEngine engine;
  SceneRenderer renderer(engine);
  renderer.upload(scene);
  CHECK(engine.origin().x == Approx(centre.x).margin(1e-6));
  CHECK(engine.origin().y == Approx(centre.y).margin(1e-6));
  const Bounds b = renderer.bounds(scene);
  CHECK(b.min.x == Approx(-10.0f).margin(1e-4));
  CHECK(b.max.z == Approx(10.0f).margin(1e-4));

  FrameSettings frame;
  frame.camera.fit(b, 1.5f);
  renderer.draw(scene, frame);
  // The triad is always drawn; there is no colour bar without scalars.
  REQUIRE(engine.last_frame().size() == 2);
  CHECK(engine.last_frame()[1].kind == MockEngine::CallKind::AxisTriad);
  CHECK(engine.last_settings().scene_bounds.max.x == Approx(b.max.x));
}

TEST_CASE("render geometry with scalars brings a colour bar", "[mock_engine][scene]") {
  RenderGeometry geometry;
  RenderMesh m = triangle_at(0);
  m.scalars = {0.0f, 5.0f, 10.0f};
  geometry.triangle_meshes.push_back(m);
  GlyphSet glyphs;
  glyphs.shape = triangle_at(0);
  glyphs.instances.push_back({{1, 2, 3}, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, 4.0f});
  geometry.glyph_sets.push_back(glyphs);
  geometry.scalar_name = "sigma1";
  geometry.scalar_unit = "MPa";
  geometry.scalar_min = 0.0f;
  geometry.scalar_max = 10.0f;
  Scene scene;
  scene.add_geometry(geometry, "contours");
  share_colour_bars(scene);  // what every scene builder does last
  MockEngine engine;
  SceneRenderer renderer(engine);
  renderer.upload(scene);
  renderer.draw(scene, {});
  REQUIRE(engine.last_frame().size() == 4);
  const auto& bar = engine.last_frame()[2];
  CHECK(bar.kind == MockEngine::CallKind::ColourBar);
  CHECK(bar.bar.title == "sigma1");
  CHECK(bar.bar.unit == "MPa");
  CHECK(bar.bar.mapping.max == 10.0f);
  // Glyph bounds include the instance's translated shape.
  CHECK(engine.meshes().rbegin()->second.instances == 1);
}
