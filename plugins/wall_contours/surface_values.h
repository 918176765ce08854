// Per-vertex values and normals of an excavation surface.
#pragma once

#include <adit/geometry.h>

#include <string>
#include <vector>

namespace adit::wall_contours {

// The named scalar at each vertex: a point field as it is, a cell field
// averaged onto the vertices weighted by triangle area. Throws adit::Error
// naming the surface when the name matches neither or indices are invalid.
std::vector<double> vertex_values(const TriangleSurface& surface, const std::string& name, std::string& unit);

// Area-weighted vertex normals (right-hand, from the opening into rock).
std::vector<Vec3> vertex_normals(const TriangleSurface& surface);

}  // namespace adit::wall_contours
