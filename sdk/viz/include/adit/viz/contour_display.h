// The parameters the two contour displays (wall contours, cutting planes)
// share, read and checked in one place: how many intervals, bands or
// smooth, contour lines, opacity, and the contour range.
#pragma once

#include <adit/viz/contour_bands.h>
#include <adit/viz/contour_mesh.h>

#include <adit/parameter_reading.h>

namespace adit::viz {

struct ContourDisplay {
  int count = 10;  // intervals, 1 to 256
  ContourMode mode = ContourMode::Bands;
  bool lines = false;
  float opacity = 1.0f;  // clamped to [0, 1]
};

// The visualizer's integer "count", choice "mode" (bands / smooth), boolean
// "lines" and real "opacity", read through its own descriptions.
ContourDisplay contour_display(const ParameterReader& params);

// count intervals over the shown values' range [lo, hi], or over the
// user's "min" / "max" (optional-number text parameters) where given;
// throws adit::Error when max < min.
ContourLevels contour_levels(const ParameterReader& params, double lo, double hi, int count);

}  // namespace adit::viz
