#include "render/colour_bars.h"

#include <algorithm>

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
  for (const SceneLayer& layer : scene.layers)
    if (shows_field(layer))
      include_range(ranges, {layer.field, layer.unit, layer.style.scalars.min, layer.style.scalars.max});
  return ranges;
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
    mapping.min = range.min;
    mapping.max = range.max > range.min ? range.max : range.min + 1.0f;
    if (banded) mapping.bands = banded->fixed_bands;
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
