// "Colour by quality": each excavation mesh coloured per triangle by its
// aspect ratio or its minimum angle (meshcheck/triangle_shape.h), with a
// banded colour bar on which the limit is a band boundary.
//
// Aspect ratio: coolwarm from 1 to 2L - 1 (L the limit, 3 by default) in 8
// bands, so the limit is the middle boundary where blue turns red: every red
// triangle is over the limit. Minimum angle: inferno from 0 to 60 degrees in
// bands of the limit angle's width (the smallest angle a triangle within L
// can have, 16.8 degrees for L = 3): the first band, the darkest, holds the
// triangles that are over the limit whatever their other angles.
#pragma once

#include "render/scene.h"

#include <adit/geometry.h>

#include <optional>
#include <string>
#include <vector>

namespace adit::render {

enum class QualityMeasure { AspectRatio, MinAngle };

const char* quality_measure_name(QualityMeasure measure);  // "aspect ratio", "min angle"

// One value per triangle. Triangles with an index out of range or a
// non-finite corner get the worst value of the colour range (so they stand
// out), degenerate ones too.
std::vector<float> triangle_quality(const TriangleSurface& surface, QualityMeasure measure,
                                    double aspect_limit = 3.0);

// The banded mapping and its colour bar ("aspect ratio (limit 3)").
ScalarMapping quality_mapping(QualityMeasure measure, double aspect_limit = 3.0);
ColourBar quality_colour_bar(QualityMeasure measure, double aspect_limit = 3.0);

// Adds the surface coloured per triangle (each triangle one flat colour).
SceneLayer& add_quality_surface(Scene& scene, const TriangleSurface& surface, QualityMeasure measure,
                                double aspect_limit = 3.0);

}  // namespace adit::render
