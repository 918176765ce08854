// Render geometry as VTK XML PolyData (.vtp, ASCII), which ParaView opens:
// triangle meshes and expanded glyph instances as polys, line sets as lines,
// point data "<scalar_name>" and "Normals", cell data "part" (which mesh,
// line set or glyph set a cell came from: meshes first, then glyph sets,
// then line sets) and field data "scalar_range".
#pragma once

#include <adit/render_geometry.h>

#include <ostream>
#include <string>

namespace adit::core {

// Missing normals are computed from the triangles (zero on lines), missing
// scalars written as 0. Throws adit::Error if an index is out of range.
void write_vtp(const RenderGeometry& geometry, std::ostream& out);

// Same, to a file; throws adit::Error naming the path if it cannot be written.
void write_vtp_file(const RenderGeometry& geometry, const std::string& path);

// The glyph set's shape placed at every instance: positions mapped by the
// instance axes, normals by their inverse transpose, scalars the instance's.
RenderMesh expand_glyphs(const GlyphSet& glyphs);

}  // namespace adit::core
