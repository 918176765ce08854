// What visualizers return instead of calling OpenGL: triangles, lines and
// instanced glyphs with per-vertex scalars. The host draws and exports it.
#pragma once

#include <adit/geometry.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace adit {

//   positions, normals, scalars  #V each (normals and scalars may be empty)
//   indices                      3 per triangle, or 2 per line segment
struct RenderMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<float> scalars;
  std::vector<std::uint32_t> indices;
  float opacity = 1.0f;
};

// One shape drawn many times. Each instance maps the shape's local frame:
// world = origin + axes[0] * x + axes[1] * y + axes[2] * z (axes carry scale).
struct GlyphInstance {
  Vec3 origin;
  std::array<Vec3, 3> axes;
  float scalar = 0.0f;
};

struct GlyphSet {
  RenderMesh shape;  // triangles in the unit frame
  std::vector<GlyphInstance> instances;
};

struct RenderGeometry {
  std::vector<RenderMesh> triangle_meshes;
  std::vector<RenderMesh> line_sets;
  std::vector<GlyphSet> glyph_sets;
  std::string scalar_name;  // what the scalars mean, e.g. "sigma1"
  std::string scalar_unit;  // e.g. "MPa"
  float scalar_min = 0.0f, scalar_max = 1.0f;  // suggested colour range
};

}  // namespace adit
