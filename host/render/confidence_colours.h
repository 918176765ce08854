// Velocity with confidence (issue 13, section 4): a contoured value whose
// contour interval picks one of six hues (red, yellow, green, cyan, blue,
// magenta, cycling) and whose confidence (0 to 1) sets the HSV saturation,
// so full confidence gives the pure hue and none gives white, where the
// contour lines fade out too. Pure functions, shared by the scene's
// recolouring of such layers (confidence_layers.h) and its tests.
#pragma once

#include <adit/grid.h>

#include <glm/vec3.hpp>

namespace adit::render {

// Confidence is drawn in tenths (0, 0.1, ... 1): so many saturation steps.
constexpr int kConfidenceSteps = 10;

// HSV to RGB, all in [0, 1] but the hue in degrees (any, taken mod 360).
glm::vec3 hsv_to_rgb(float hue_degrees, float saturation, float value);

// The contour interval a value lies in: 0 for [first_level, first_level +
// interval), negative below. `interval` > 0.
int contour_interval(double value, double first_level, double interval);

// The hue of an interval in degrees: 0 red, 60 yellow, 120 green, 180 cyan,
// 240 blue, 300 magenta, then red again (interval 6, and -1 is magenta).
float interval_hue(int interval);

// The fill of an interval at a confidence: saturation = confidence clamped
// to [0, 1] (NaN counts as 0), value 1.
glm::vec3 confidence_fill(int interval, double confidence);

// A contour line's colour: near black at full confidence, white at none.
glm::vec3 confidence_line(double confidence);

// The mean of the confidence at the 8 corners of the grid cell holding
// `point` (fewer on a flat axis; NaN corners left out). NaN when the point
// is outside the grid or every corner is NaN. `confidence` has one value
// per grid point.
double mean_corner_confidence(const Grid3D& grid, const Field& confidence, Vec3 point);

}  // namespace adit::render
