// `--grid ox,oy,oz,sx,sy,sz,nx,ny,nz` (origin and size in m, cells per
// axis) of `adit interpolate` and `adit density`, read as a model file's grid.
#pragma once

#include "core/model/model.h"

#include <string>

namespace adit::cli {

// A flat axis (size 0, 0 cells) is allowed when `allow_flat` (a plane of
// points); a density needs a cell volume, so it passes false. At most 2e8
// points. Throws UsageError naming what is wrong.
core::GridSpec parse_grid_argument(const std::string& text, const std::string& name,
                                   bool allow_flat);

}  // namespace adit::cli
