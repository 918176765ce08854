// Hidden impostor spheres left out (render/sphere_occlusion.h) do not
// change the picture: a dense catalogue at mine coordinates, sized and
// coloured by magnitude and cut by a wall, drawn by the engine with and
// without leaving them out, at one and four samples a pixel and in
// perspective and orthographic views: every pixel the same, while a good
// part of the events is left out (at one sample a pixel); none when the
// events are transparent.
#include "event_blob.h"
#include "render/document_scene.h"
#include "render/event_layer.h"
#include "render/gl_engine.h"
#include "render/offscreen_context.h"

#include <catch2/catch.hpp>

#include <random>

using namespace adit;
using namespace adit::render;

namespace {

const Vec3 kOffset = test::kMineOffset;

// 20,000 events in a 60 m blob, Gutenberg-Richter magnitudes (b = 1).
Scene dense_scene(core::Document& document) {
  std::exponential_distribution<double> above(2.302585);
  test::add_event_blob(document, 20000, 30.0, 11,
                       [&](int, std::mt19937& random) { return -2.0 + above(random); });
  Scene scene = scene_from_document(document, SceneOptions{});
  TriangleSurface wall;
  wall.name = "wall";
  wall.vertices = {kOffset + Vec3{-60, -60, -20}, kOffset + Vec3{60, -60, 20},
                   kOffset + Vec3{0, 60, 0}};
  wall.triangles = {{0, 1, 2}};
  scene.add_surface(wall).style.colour = {0.2f, 0.8f, 0.3f};
  return scene;
}

struct Drawn {
  Image image;
  std::size_t hidden = 0;
};

Drawn draw(GlEngine& engine, SceneRenderer& renderer, const Scene& scene, ViewPreset view,
           float zoom, bool occlusion) {
  engine.set_sphere_occlusion(occlusion);
  FrameSettings frame;
  frame.width = 640;
  frame.height = 400;
  frame.camera.set_axes(scene.axes);
  frame.camera.set_view(view);
  frame.camera.fit(renderer.bounds(scene), float(frame.width) / float(frame.height));
  frame.camera.zoom(zoom);
  renderer.draw(scene, frame);
  return {engine.read_pixels(), engine.hidden_spheres()};
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  std::size_t n = 0;
  for (std::size_t p = 0; p < a.rgba.size(); p += 4)
    n += a.rgba[p] != b.rgba[p] || a.rgba[p + 1] != b.rgba[p + 1] || a.rgba[p + 2] != b.rgba[p + 2];
  return n;
}

}  // namespace

TEST_CASE("leaving hidden spheres out changes no pixel of the picture", "[egl]") {
  core::Document document;
  const Scene scene = dense_scene(document);
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  CHECK(engine.sphere_occlusion() == GlEngine::software_renderer());  // the default
  SceneRenderer renderer(engine);
  renderer.upload(scene);
  struct View {
    ViewPreset preset;
    float zoom;
    int samples;
  };
  for (const View& v : {View{ViewPreset::Iso, 1.0f, 1}, View{ViewPreset::Iso, 1.0f, 4},
                        View{ViewPreset::Iso, 2.5f, 1}, View{ViewPreset::North, 1.5f, 1},
                        View{ViewPreset::North, 1.5f, 4}}) {
    INFO("view " << int(v.preset) << ", zoom " << v.zoom << ", " << v.samples << " samples");
    engine.set_samples(v.samples);
    const Drawn all = draw(engine, renderer, scene, v.preset, v.zoom, false);
    const Drawn fewer = draw(engine, renderer, scene, v.preset, v.zoom, true);
    CHECK(all.hidden == 0);
    // A dense cloud: many behind others, in frames of one sample a pixel
    // (multisampled ones, the still frames, draw every sphere).
    if (v.samples == 1)
      CHECK(fewer.hidden > 20000 / 100);
    else
      CHECK(fewer.hidden == 0);
    CHECK(differing_pixels(all.image, fewer.image) == 0);
  }
  // Transparent events show what is behind them: none is left out.
  Scene transparent = scene;
  REQUIRE(transparent.layers[0].kind == LayerKind::Spheres);
  transparent.layers[0].style.opacity = 0.5f;
  SceneRenderer see_through(engine);
  see_through.upload(transparent);
  engine.set_samples(1);
  CHECK(draw(engine, see_through, transparent, ViewPreset::Iso, 1.0f, true).hidden == 0);
  CHECK(engine.take_errors().empty());
}
