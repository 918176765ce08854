// One picture of a scene without any window: the path of `adit render` and
// of the offscreen tests. Uses EGL surfaceless, so no X display is needed.
#pragma once

#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace adit::render {

struct PictureOptions {
  int width = 1280, height = 800;
  ViewPreset view = ViewPreset::Iso;  // plan and the horizontal views are orthographic
  std::string title;                  // top left, when not empty
  bool scale_bar = false;             // in orthographic views
};

// Throws adit::Error when no context can be made or the scene is empty.
Image render_picture(const Scene& scene, const PictureOptions& options);

}  // namespace adit::render
