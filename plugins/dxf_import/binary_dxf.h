// Binary DXF (AutoCAD's "AutoCAD Binary DXF\r\n\x1a\0" files) as the ASCII
// group stream dxflib reads: the same (group code, value) pairs, so both
// encodings of a drawing give the same entities. Group codes are one byte
// (R12 and older; 255 escapes a two-byte code) or two bytes (R13 on), little
// endian; a value's type follows from its group code (DXF reference, "Group
// code value types"): zero-terminated strings, 1-byte booleans, 2-, 4- and
// 8-byte integers, 8-byte doubles, and length-prefixed binary chunks.
#pragma once

#include <string>
#include <string_view>

namespace adit::dxf {

// True when the bytes start with the binary DXF sentinel.
bool is_binary_dxf(std::string_view bytes);

// The ASCII DXF text of a binary DXF file: doubles written so they read back
// exactly, binary chunks as hex. Throws adit::Error naming `label` and the
// byte offset of the group that is cut short or has an unknown group code.
std::string ascii_from_binary_dxf(const std::string& label, std::string_view bytes);

}  // namespace adit::dxf
