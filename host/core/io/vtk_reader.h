// Reads the VTK XML files `adit solve` writes (see vtk_writer.h) and those
// VTK's own writers write in any of their data modes: ASCII, inline binary
// (base64), appended raw or appended base64 (VTK's default), zlib-compressed
// or not, with UInt32 or UInt64 headers: image data (.vti)
// as a Grid3D with its point fields and opening mask (from inside_opening,
// the vtkGhostType hidden-point flag or NaN values, which come back as 0),
// unstructured grids (.vtu) of triangles as excavation surfaces with point
// and cell fields, split again by the "surface_index" cell array and named
// by the "surface_names" field data (older files: "surface", "mask").
// Field kinds follow the component count: 1 scalar, 3 vector, 6 symmetric
// tensor (xx yy zz xy yz xz, the SDK order). Units are not stored in these
// files, so fields come back without one.
#pragma once

#include <adit/visualizer.h>

#include <map>
#include <string>
#include <vector>

namespace adit::core {

// The grid is named after the file's stem. Throws adit::Error naming the
// file and line on anything unexpected.
Grid3D read_vti(const std::string& path);

// Surfaces are named from "surface_names", else "<stem> <n>" for the n-th
// value of "surface_index".
std::vector<TriangleSurface> read_vtu(const std::string& path);

// Either of the above by the file's VTKFile type, as visualizer input.
VisualInput read_vtk_result(const std::string& path);

// The same from text already in memory (`path` is only used in messages).
VisualInput parse_vtk_result(const std::string& text, const std::string& path);

// Every DataArray of the piece's PointData and CellData exactly as stored
// (file order, NaN kept, any component count), keyed "PointData/NAME" and
// "CellData/NAME": for tests and tools that check a file's contents.
std::map<std::string, std::vector<double>> parse_vtk_arrays(const std::string& text, const std::string& path);

}  // namespace adit::core
