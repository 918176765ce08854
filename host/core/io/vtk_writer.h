// VTK XML files that ParaView opens: triangle surfaces with their point and
// cell fields as an unstructured grid (.vtu), and 3D grids with their point
// fields as image data (.vti). Binary (appended, zlib-compressed, as
// ParaView writes) by default, ASCII on request. 6-component fields are
// symmetric tensors in VTK's order (xx yy zz xy yz xz). Every file carries
// field data with units, sign convention and what `metadata` knows
// (result_metadata.h), holds no inf, and NaN only at grid points inside an
// opening. Files are written atomically: a failure leaves the old file.
#pragma once

#include "core/io/result_metadata.h"
#include "core/io/vtk_data_arrays.h"

#include <adit/geometry.h>
#include <adit/grid.h>

#include <string>
#include <vector>

namespace adit::core {

// All surfaces in one grid; a field is written when every surface has it
// with one item per vertex (point fields) or per triangle (cell fields).
// The cell array "surface_index" numbers the surfaces from 0 and the field
// data string array "surface_names" names them in that order. Throws
// adit::Error naming the path when the file cannot be written, or the
// field and item at a value that is NaN or infinite.
void write_vtu(const std::string& path, const std::vector<TriangleSurface>& surfaces,
               const ResultMetadata& metadata = {}, VtkEncoding encoding = VtkEncoding::Binary);

// Grid points with every field of one item per point. Points inside an
// opening (grid.mask != 0) are holes the VTK way: NaN in every field and
// hidden by the point array "vtkGhostType" (HIDDENPOINT = 2), so ParaView
// skips them; "inside_opening" (UInt8, 1 inside) says the same plainly.
// NaN or inf at any other point is refused with an adit::Error.
void write_vti(const std::string& path, const Grid3D& grid, const ResultMetadata& metadata = {},
               VtkEncoding encoding = VtkEncoding::Binary);

// vtkDataSetAttributes::HIDDENPOINT, the ghost flag of a blanked point.
inline constexpr std::uint8_t kVtkHiddenPoint = 2;

}  // namespace adit::core
