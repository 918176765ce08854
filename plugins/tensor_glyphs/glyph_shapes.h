// Unit glyph shapes in their local frame (x = the glyph's main axis),
// triangles with outward normals, for GlyphSet::shape.
#pragma once

#include <adit/render_geometry.h>

namespace adit::tensor_glyphs {

// The box [-1/2, 1/2]^3, flat-shaded faces.
RenderMesh unit_plate();

// A double-headed arrow from x = -1/2 to 1/2 with a circular section of
// radius 1/2 at the heads (axes 1 and 2 stretch it into an ellipse).
RenderMesh double_arrow(int segments = 16);

// A single arrow from x = 0 to 1, head radius 1/2.
RenderMesh single_arrow(int segments = 16);

}  // namespace adit::tensor_glyphs
