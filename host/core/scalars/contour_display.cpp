#include "core/scalars/contour_display.h"

#include "core/scalars/param_access.h"

#include <adit/error.h>

#include <algorithm>
#include <string>

namespace adit::core {

ContourDisplay contour_display(const ParamValues& params) {
  ContourDisplay d;
  const long long count = integer_or(params, "count", 10);
  if (count < 1 || count > 256) throw Error("parameter 'count' must be between 1 and 256");
  d.count = static_cast<int>(count);
  const std::string mode = text_or(params, "mode", "bands");
  if (mode != "bands" && mode != "smooth") throw Error("parameter 'mode': '" + mode + "' is not bands or smooth");
  d.mode = mode == "smooth" ? ContourMode::Smooth : ContourMode::Bands;
  d.lines = boolean_or(params, "lines", false);
  d.opacity = static_cast<float>(std::clamp(real_or(params, "opacity", 1.0), 0.0, 1.0));
  return d;
}

ContourLevels contour_levels(const ParamValues& params, double lo, double hi, int count) {
  lo = optional_real(params, "min", lo);
  hi = optional_real(params, "max", hi);
  if (hi < lo) throw Error("contour range: max " + std::to_string(hi) + " is below min " + std::to_string(lo));
  return ContourLevels(lo, hi, count);
}

}  // namespace adit::core
