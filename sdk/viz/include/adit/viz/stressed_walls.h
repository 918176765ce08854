// The walls a visualizer cuts or clips at: the input's surfaces that carry
// stresses (the solve's wall results), not other surfaces shown with them.
#pragma once

#include <adit/visualizer.h>

#include <vector>

namespace adit::viz {

std::vector<TriangleSurface> stressed_walls(const VisualInput& input);

}  // namespace adit::viz
