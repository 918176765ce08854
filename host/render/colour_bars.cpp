#include "render/colour_bars.h"

#include "render/strength_colours.h"

#include <algorithm>
#include <cmath>

namespace adit::render {
namespace {

bool shows_field(const SceneLayer& layer) { return layer.style.use_scalars && !layer.field.empty(); }

}  // namespace

void include_range(std::vector<FieldRange>& ranges, const FieldRange& range) {
  auto same = [&](const FieldRange& r) { return r.field == range.field && r.unit == range.unit; };
  auto found = std::find_if(ranges.begin(), ranges.end(), same);
  if (found == ranges.end()) {
    ranges.push_back(range);
  } else {
    found->min = std::min(found->min, range.min);
    found->max = std::max(found->max, range.max);
  }
}

std::vector<FieldRange> field_ranges(const Scene& scene) {
  std::vector<FieldRange> ranges;
  for (const SceneLayer& layer : scene.layers) {
    if (!shows_field(layer)) continue;
    const bool known = layer.value_min <= layer.value_max;
    include_range(ranges, {layer.field, layer.unit, known ? layer.value_min : layer.style.scalars.min,
                           known ? layer.value_max : layer.style.scalars.max});
  }
  return ranges;
}

FieldRange round_range(const FieldRange& range, int intervals) {
  if (is_strength_factor(range.field)) {
    // Always 0 to 2, so SF = 1 is the middle edge (strength_colours.h).
    const ScalarMapping mapping = strength_factor_mapping(intervals);
    FieldRange fixed = range;
    fixed.min = mapping.min;
    fixed.max = mapping.max;
    return fixed;
  }
  intervals = std::max(intervals, 1);
  const double lo = range.min, hi = range.max > range.min ? range.max : range.min + 1.0;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return range;
  // Float ranges that are already round (a layer built over a rounded
  // range) must come back unchanged: compare with a relative tolerance.
  const double tolerance = 1e-5 * (hi - lo);
  const double decade = std::pow(10.0, std::floor(std::log10((hi - lo) / intervals)));
  // The smallest round step whose ticks, starting at a multiple of the
  // step's power of ten, cover the range: ticks are then multiples of a
  // quarter of that power (0, 6, 12 or 23, 26, 29 or 0, 1.25, 2.5).
  for (double unit : {0.1 * decade, decade, 10 * decade})
    for (double mantissa : {1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.5, 8.0}) {
      const double step = mantissa * unit;
      const double start = std::floor((lo + tolerance) / unit) * unit;
      if (start + step * intervals >= hi - tolerance) {
        FieldRange rounded = range;
        rounded.min = float(start);
        rounded.max = float(start + step * intervals);
        return rounded;
      }
    }
  return range;
}

namespace {

int requested_intervals(const Scene& scene, const std::string& field, const std::string& unit) {
  const SceneLayer* first = nullptr;
  for (const SceneLayer& layer : scene.layers) {
    if (!shows_field(layer) || layer.field != field || layer.unit != unit) continue;
    if (layer.fixed_bands > 0) return layer.fixed_bands;
    if (!first) first = &layer;
  }
  return first && first->style.scalars.bands > 0 ? first->style.scalars.bands : 8;
}

}  // namespace

int field_intervals(const Scene& scene, const std::string& field, const std::string& unit) {
  const int requested = requested_intervals(scene, field, unit);
  return is_strength_factor(field) ? strength_factor_intervals(requested) : requested;
}

void share_colour_bars(Scene& scene) {
  std::vector<ColourBar> bars;
  for (const FieldRange& range : field_ranges(scene)) {
    const SceneLayer* first = nullptr;
    const SceneLayer* banded = nullptr;
    for (const SceneLayer& layer : scene.layers) {
      if (!shows_field(layer) || layer.field != range.field || layer.unit != range.unit) continue;
      if (!first) first = &layer;
      if (!banded && layer.fixed_bands > 0) banded = &layer;
    }
    ScalarMapping mapping = (banded ? banded : first)->style.scalars;
    if (banded) mapping.bands = banded->fixed_bands;
    // A strength factor looks the same in every picture, banded or smooth.
    if (is_strength_factor(range.field)) mapping = strength_factor_mapping(mapping.bands);
    const FieldRange rounded = round_range(range, mapping.bands > 0 ? mapping.bands : 8);
    mapping.min = rounded.min;
    mapping.max = rounded.max;
    for (SceneLayer& layer : scene.layers)
      if (shows_field(layer) && layer.field == range.field && layer.unit == range.unit)
        layer.style.scalars = mapping;
    bars.push_back(ColourBar{mapping, range.field, range.unit});
  }
  // Bars of unnamed colourings (a quality measure) were set directly.
  for (const ColourBar& bar : scene.colour_bars) {
    auto named = [&](const ColourBar& b) { return b.title == bar.title && b.unit == bar.unit; };
    if (std::none_of(bars.begin(), bars.end(), named)) bars.push_back(bar);
  }
  scene.colour_bars = std::move(bars);
}

}  // namespace adit::render
