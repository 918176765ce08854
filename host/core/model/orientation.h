// Directions given as trend and plunge (degrees), the geologists' convention:
// trend is the azimuth of the direction's horizontal projection, clockwise
// from north; plunge is the angle below the horizontal, positive downward.
#pragma once

#include <adit/viz/axes.h>

#include <adit/geometry.h>

namespace adit::core {

struct TrendPlunge {
  double trend = 0.0;   // degrees clockwise from north, in [0, 360)
  double plunge = 0.0;  // degrees below horizontal, in [-90, 90]
};

// Unit vector in east, north, up components.
Vec3 enu_from_trend_plunge(TrendPlunge direction);
// Unit vector in the model frame `axes`.
Vec3 model_vector_from_trend_plunge(const Axes& axes, TrendPlunge direction);
// For any nonzero vector in the model frame; the result has plunge >= 0
// (a line's lower half), trend in [0, 360).
TrendPlunge trend_plunge_from_model_vector(const Axes& axes, Vec3 v);

}  // namespace adit::core
