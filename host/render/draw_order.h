// The order a frame is drawn in, shared by the backends: opaque meshes as
// submitted, then transparent ones from far to near (by bounding-box centre).
// The OpenGL backend composites the transparent ones order-independently
// (weighted blended OIT, see gl_engine.cpp), so their order no longer
// changes the picture; it only keeps the draw lists deterministic.
#pragma once

#include "render/bounds.h"
#include "render/camera.h"

#include <cstddef>
#include <vector>

namespace adit::render {

struct DrawItem {
  Bounds bounds;
  float opacity = 1.0f;
};

// Indices into items in drawing order.
std::vector<std::size_t> draw_order(const std::vector<DrawItem>& items, const Camera& camera);

}  // namespace adit::render
