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

// Whether the grid has more than one point along every axis.
bool is_volume_grid(const Grid3D& grid);

// For visualizers that work best (or only) in a volume: the grid called
// `name`, or when name is empty the first grid with points along all three
// axes (a model's first grid is often a flat section). When every grid is
// flat, the first grid if flat_allowed, else adit::Error saying why nothing
// can be drawn; a named flat grid is refused too unless flat_allowed.
// `drawing` names what is drawn, for the message ("stress ribbons").
const Grid3D& select_volume_grid(const VisualInput& input, const std::string& name, const std::string& drawing,
                                 bool flat_allowed);

// The smallest spacing along the axes the grid extends over (a flat axis's
// spacing means nothing); 1 for a grid of one point.
double smallest_spacing(const Grid3D& grid);

}  // namespace adit::viz
