// One colour mapping per field in a picture. Walls coloured by sigma1 next
// to a cutting plane of sigma1 with its own range would show one bar and two
// meanings for each colour, so every layer that shows a field takes one
// shared range (the union of the layers' ranges) and the field gets one bar,
// labelled with its name and unit; a second field gets a second bar.
#pragma once

#include "render/scene.h"

#include <string>
#include <vector>

namespace adit::render {

// The shared range of one field over the scalar-coloured layers.
struct FieldRange {
  std::string field, unit;
  float min = 0, max = 1;
};

// Per field, in the order the fields first appear among the scalar-coloured
// layers with a field name: the union of their value ranges (of their
// mapping ranges where the values' range is not known).
std::vector<FieldRange> field_ranges(const Scene& scene);
// Widens the range of range.field (or adds it, last) to cover range.
void include_range(std::vector<FieldRange>& ranges, const FieldRange& range);

// The smallest range covering [min, max] in `intervals` steps of a round
// size (1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 7.5 or 8 times a power of ten) from a
// multiple of that power, so every tick of the bar is a short number
// (0, 6, 12, ... 48 or 23, 26, ... 53). Unchanged for such a range. A
// strength factor always spans 0 to 2 (strength_colours.h).
FieldRange round_range(const FieldRange& range, int intervals);

// The interval count a field's bar gets: that of its first layer whose
// visualizer fixed its bands, else its first layer's, else 8 (smooth); for
// a strength factor, the nearest of 4, 8 or 10 (strength_colours.h).
int field_intervals(const Scene& scene, const std::string& field, const std::string& unit);

// Gives every scalar-coloured layer with a field name its field's shared
// mapping, rounded (round_range), and sets scene.colour_bars, one per field
// (a strength factor: strength_factor_mapping, whatever map was asked). The colour map, and the
// interval count of the bar, are those of the field's first layer whose
// visualizer fixed its bands (SceneLayer::fixed_bands), else of its first
// layer. Bars already in the scene for unnamed colourings (mesh quality)
// are kept after them.
void share_colour_bars(Scene& scene);

}  // namespace adit::render
