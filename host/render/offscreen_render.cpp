#include "render/offscreen_render.h"

#include "render/gl_engine.h"
#include "render/offscreen_context.h"

#include <adit/error.h>

namespace adit::render {

Image render_picture(const Scene& scene, const PictureOptions& options) {
  if (scene.empty()) throw Error("nothing to draw: the scene has no triangles, lines or glyphs");
  auto context = create_egl_surfaceless_context();
  GlEngine engine;
  Image image;
  {
    SceneRenderer renderer(engine);
    renderer.upload(scene);
    FrameSettings frame;
    frame.width = options.width;
    frame.height = options.height;
    frame.camera.set_axes(scene.axes);
    frame.camera.set_view(options.view);
    frame.title = options.title;
    frame.scale_bar = options.scale_bar;
    frame.camera.fit(renderer.bounds(scene), float(options.width) / float(options.height));
    renderer.draw(scene, frame);
    image = engine.read_pixels();
  }
  std::vector<std::string> errors = engine.take_errors();
  if (!errors.empty()) throw Error(errors.front());
  return image;
}

}  // namespace adit::render
