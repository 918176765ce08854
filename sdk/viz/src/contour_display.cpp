#include <adit/viz/contour_display.h>

#include <adit/error.h>

#include <algorithm>
#include <string>

namespace adit::viz {

ContourDisplay contour_display(const ParameterReader& params) {
  ContourDisplay d;
  const long long count = params.integer("count");
  if (count < 1 || count > 256)
    throw Error(params.component() + ": parameter 'count' must be between 1 and 256");
  d.count = static_cast<int>(count);
  d.mode = params.choice("mode") == "smooth" ? ContourMode::Smooth : ContourMode::Bands;
  d.lines = params.boolean("lines");
  d.opacity = static_cast<float>(std::clamp(params.real("opacity"), 0.0, 1.0));
  return d;
}

ContourLevels contour_levels(const ParameterReader& params, double lo, double hi, int count) {
  lo = params.optional_real("min").value_or(lo);
  hi = params.optional_real("max").value_or(hi);
  if (hi < lo) throw Error("contour range: max " + std::to_string(hi) + " is below min " + std::to_string(lo));
  return ContourLevels(lo, hi, count);
}

}  // namespace adit::viz
