// Surfaces re-expressed in a file's axis convention before writing, the
// inverse of what the importers do on reading (plugins/surface_io
// map_surface): vertices go through to_file, and when the mapping mirrors,
// each triangle's winding is reversed so its normal still points from the
// opening into the rock once the file is read back with the same mapping.
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>

#include <vector>

namespace adit::core {

// surfaces  model coordinates; returns the same surfaces in file coordinates.
std::vector<TriangleSurface> in_file_axes(std::vector<TriangleSurface> surfaces,
                                          const FileAxisMapping& mapping);

}  // namespace adit::core
