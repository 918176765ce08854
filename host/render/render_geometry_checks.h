// Checks of render geometry (meshes, line sets, glyph sets) that every
// render backend runs before accepting it; not the excavation mesh checks,
// which are host/meshcheck/.
#pragma once

#include "render/bounds.h"

#include <adit/render_geometry.h>

#include <functional>
#include <string>

namespace adit::render {

// Empty when the mesh is well formed; otherwise what is wrong, naming `what`
// ("triangle mesh", "line set"). indices_per_primitive: 3 or 2.
std::string check_mesh(const RenderMesh& mesh, int indices_per_primitive, const std::string& what);
std::string check_glyphs(const GlyphSet& glyphs);

// Bounds of the positions after `to_scene`; glyph sets use each instance's
// transformed shape.
Bounds mesh_bounds(const RenderMesh& mesh, const std::function<glm::vec3(Vec3)>& to_scene);
Bounds glyph_bounds(const GlyphSet& glyphs, const std::function<glm::vec3(Vec3)>& to_scene);

}  // namespace adit::render
