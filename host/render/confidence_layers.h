// Velocity with confidence in the scene: the layers of a visual layer whose
// parameters ask for colouring = hsv_confidence (the cutting plane offers
// it) are recoloured after they are built, since a visualizer returns one
// scalar per vertex and the engine colours a layer by one mapping. Each
// banded triangle takes its contour interval's hue (confidence_colours.h)
// at the saturation of the mean corner confidence of the grid cell under
// its centre, in tenths: triangles of one colour become one flat-coloured
// layer. Contour lines fade to white with the confidence. The field's
// colour bar goes when no other layer uses it, as its map no longer applies.
#pragma once

#include "core/document/document.h"
#include "render/scene.h"

#include <adit/grid.h>

#include <string>
#include <vector>

namespace adit::render {

// Recolours the scalar layers named `layer_name`; the interval of a
// triangle is found from its layer's mapping (min, max, bands). The first
// of `grids` holding `confidence_field` and the point gives the confidence;
// none: 0 (white).
void colour_by_confidence(Scene& scene, const std::string& layer_name, const std::vector<const Grid3D*>& grids,
                          const std::string& confidence_field);

// For every visual layer of the document with colouring = hsv_confidence,
// over the grids of its datasets.
void colour_by_confidence(Scene& scene, const core::Document& document);

}  // namespace adit::render
