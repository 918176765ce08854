// A grid box typed as one line, "ox,oy,oz,sx,sy,sz,nx,ny,nz" (origin and
// size in m, cells per axis), as `adit interpolate --grid`, `adit density
// --grid` and the desktop program's `interpolate` script line take it.
#pragma once

#include "core/model/model.h"

#include <string>

namespace adit::core {

// A flat axis (size 0, 0 cells) is allowed when `allow_flat` (a plane of
// points); a density needs a cell volume, so it passes false. At most 2e8
// points. Throws adit::Error starting with `what` (the option's name)
// saying what is wrong.
GridSpec parse_grid_box(const std::string& text, const std::string& name, bool allow_flat,
                        const std::string& what);

// The same line for a box (numbers as the shortest text that reads back exactly).
std::string grid_box_text(const GridSpec& spec);

}  // namespace adit::core
