// SDK geometry -> render meshes: triangle surfaces with normals that are
// smooth across gentle bends and sharp at creases, polylines as segments.
#pragma once

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <string>
#include <vector>

namespace adit::render {

// Every triangle gets its own three vertices; each vertex normal averages the
// normals (area-weighted) of the triangles around it that bend less than
// crease_degrees from its own. scalar_field: a point or cell scalar field of
// the surface copied to the vertices ("" for none). Throws adit::Error naming
// the surface when an index is out of range or the field is missing.
RenderMesh surface_render_mesh(const TriangleSurface& surface, const std::string& scalar_field = "",
                               double crease_degrees = 40.0);

// Line segments of all polylines (closed ones joined back to their start).
RenderMesh polyline_render_mesh(const std::vector<Polyline>& polylines);

}  // namespace adit::render
