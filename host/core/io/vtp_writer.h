// Render geometry as VTK XML PolyData (.vtp), which ParaView opens: triangle
// meshes and expanded glyph instances as polys, line sets as lines, point
// data "<scalar_name>" and "Normals", cell data "part" (which mesh, line set
// or glyph set a cell came from: meshes first, then glyph sets, then line
// sets; named in the field data "part_names") and "opacity", field data
// "scalar_range", "scalar_unit" and the metadata (result_metadata.h).
// "<scalar_name>" is the value itself at each point (the stress, never a
// band midpoint). Banded contours add the cell data "<scalar_name>_band"
// (each triangle's interval, 0 = lowest; -1 on lines and glyphs) and the
// field data "<scalar_name>_band_levels" (the interval ends).
// Binary (appended, zlib) by default, ASCII on request (vtk_data_arrays.h).
#pragma once

#include "core/io/result_metadata.h"
#include "core/io/vtk_data_arrays.h"

#include <adit/render_geometry.h>

#include <ostream>
#include <string>

namespace adit::core {

// Missing normals are computed from the triangles (zero on lines), missing
// scalars written as 0. `bands` > 0: the triangle meshes are filled
// contours of that many equal intervals over [scalar_min, scalar_max], each
// triangle within one interval (adit::viz::contour_triangles). Throws
// adit::Error if an index is out of range or a scalar or coordinate is NaN
// or infinite (naming the point).
void write_vtp(const RenderGeometry& geometry, std::ostream& out, const ResultMetadata& metadata = {},
               VtkEncoding encoding = VtkEncoding::Binary, int bands = 0);

// Same, to a file, atomically (a failure leaves the old file); throws
// adit::Error naming the path.
void write_vtp_file(const RenderGeometry& geometry, const std::string& path, const ResultMetadata& metadata = {},
                    VtkEncoding encoding = VtkEncoding::Binary, int bands = 0);

// The glyph set's shape placed at every instance: positions mapped by the
// instance axes, normals by their inverse transpose, scalars the instance's.
RenderMesh expand_glyphs(const GlyphSet& glyphs);

}  // namespace adit::core
