// Writers for triangle surfaces: OBJ (one group per surface), STL (ASCII
// with one solid per surface, or binary), OFF (all surfaces in one file).
// Coordinates are written in the shortest form that reads back to the same
// double, so OBJ, OFF and ASCII STL round-trip exactly; binary STL stores
// floats (about 7 digits: 0.1 m at mine coordinates of 1e6 m).
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>

#include <ostream>
#include <string>
#include <vector>

namespace adit::core {

void write_obj(std::ostream& out, const std::vector<TriangleSurface>& surfaces);
void write_stl_ascii(std::ostream& out, const std::vector<TriangleSurface>& surfaces);
void write_stl_binary(std::ostream& out, const std::vector<TriangleSurface>& surfaces);
void write_off(std::ostream& out, const std::vector<TriangleSurface>& surfaces);

// By extension: .obj, .stl (ASCII, exact) or .off. Throws adit::Error naming
// the path for another extension, an index out of range or a write failure.
void write_surface_file(const std::string& path, const std::vector<TriangleSurface>& surfaces);
// The same, written in a file axis convention (file_axes.h): reading the file
// back with the same mapping gives the model coordinates and windings again.
void write_surface_file(const std::string& path, const std::vector<TriangleSurface>& surfaces,
                        const FileAxisMapping& file_axes);

}  // namespace adit::core
