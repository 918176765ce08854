// VTK XML files that ParaView opens: triangle surfaces with their point and
// cell fields as an unstructured grid (.vtu), and 3D grids with their point
// fields and the opening mask as image data (.vti). ASCII encoding; 6-
// component fields are symmetric tensors in VTK's order (xx yy zz xy yz xz).
#pragma once

#include <adit/geometry.h>
#include <adit/grid.h>

#include <string>
#include <vector>

namespace adit::core {

// All surfaces in one grid; a field is written when every surface has it
// with one item per vertex (point fields) or per triangle (cell fields).
// A cell field "surface" numbers the surfaces from 0. Throws adit::Error
// naming the path when the file cannot be written.
void write_vtu(const std::string& path, const std::vector<TriangleSurface>& surfaces);

// Grid points with every field of one item per point and an unsigned-char
// "mask" (1 inside an opening: values there are not results).
void write_vti(const std::string& path, const Grid3D& grid);

}  // namespace adit::core
