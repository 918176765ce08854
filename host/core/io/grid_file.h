// A grid with its fields and mask in one binary file, exactly (doubles as
// stored, units kept), for the kept results (core/analysis/kept_results.h):
// CBOR with the arrays as little-endian binary blobs. The VTK files of
// `adit solve` are for ParaView; this one is for reading back.
#pragma once

#include <adit/grid.h>

#include <cstdint>
#include <string>
#include <vector>

namespace adit::core {

std::vector<std::uint8_t> grid_file_bytes(const Grid3D& grid);

// Throws adit::Error naming `path` (used in messages only) and what is
// wrong: not a grid file, truncated or damaged, or sizes that disagree with
// the grid's dimensions.
Grid3D parse_grid_file(const std::vector<std::uint8_t>& bytes, const std::string& path);

}  // namespace adit::core
