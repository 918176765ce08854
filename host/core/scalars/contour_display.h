// The parameters the two contour displays (wall contours, cutting planes)
// share, read and checked in one place: how many intervals, bands or
// smooth, contour lines, opacity, and the contour range.
#pragma once

#include "core/scalars/contour_bands.h"
#include "core/scalars/contour_mesh.h"

#include <adit/parameters.h>

namespace adit::core {

struct ContourDisplay {
  int count = 10;  // intervals, 1 to 256
  ContourMode mode = ContourMode::Bands;
  bool lines = false;
  float opacity = 1.0f;  // clamped to [0, 1]
};

// "count", "mode", "lines", "opacity"; throws adit::Error naming a bad one.
ContourDisplay contour_display(const ParamValues& params);

// count intervals over the shown values' range [lo, hi], or over the
// user's "min" / "max" where given; throws adit::Error when max < min.
ContourLevels contour_levels(const ParamValues& params, double lo, double hi, int count);

}  // namespace adit::core
