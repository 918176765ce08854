// A model file's grid box (origin, size, cells) as the SDK's sample lattice.
#pragma once

#include "core/model/model.h"

#include <adit/grid.h>

namespace adit::core {

// dims = cells + 1 points per axis, spacing = size / cells (1 along a flat
// axis); no fields, mask all zero.
Grid3D make_grid(const GridSpec& spec);

}  // namespace adit::core
