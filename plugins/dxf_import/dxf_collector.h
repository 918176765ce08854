// Parses DXF text with dxflib into a DxfDrawing. dxflib's typed callbacks
// give coordinates, bulges, flags, extrusions, blocks and inserts; the raw
// group pairs it also reports fill in what its callbacks omit (VERTEX flags
// and polyface face indices, handles, paper-space marks, line numbers).
#pragma once

#include "dxf_drawing.h"

#include <string>
#include <string_view>

namespace adit::dxf {

// Throws adit::Error naming `label` for input that is not a DXF drawing
// (no SECTION) or holds non-finite numbers; binary DXF is read as its ASCII
// pairs (binary_dxf.h), a damaged one refused naming the byte offset.
DxfDrawing collect_drawing(const std::string& label, std::string_view bytes);

}  // namespace adit::dxf
