// Small parsing and selection helpers the visualizers share.
#pragma once

#include <adit/visualizer.h>

#include <string>
#include <vector>

namespace adit::viz {

// "10, 20 30" -> {10, 20, 30}. Throws adit::Error naming `what` on a token
// that is not a finite number.
std::vector<double> parse_value_list(const std::string& text, const std::string& what);

// The grid called `name`, or the first grid when name is empty; throws
// adit::Error listing the grids when there is none or no such name.
const Grid3D& select_grid(const VisualInput& input, const std::string& name);

}  // namespace adit::viz
