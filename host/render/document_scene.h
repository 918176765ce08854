// What the viewport and `adit render` show of a document: excavation meshes
// (or their parts while unassembled) lit in a rock-like colour, polyline
// sets as lines, dataset surfaces coloured by their first scalar field,
// event catalogues as spheres (event_layer.h), other point sets as small
// cubes; the triad follows the model's axes. Once an analysis has results
// (a dataset without a source file, with surfaces), the
// plain excavation meshes are left out: the result walls lie on them.
#pragma once

#include "core/document/document.h"
#include "render/event_layer.h"
#include "render/quality_colouring.h"
#include "render/scene.h"

#include <optional>

namespace adit::render {

struct SceneOptions {
  bool wireframe = false;
  ColourMapId colour_map = ColourMapId::Viridis;
  int colour_bands = 10;
  // Leave out the analysis results' wall surfaces (a visual layer draws them).
  bool hide_result_walls = false;
  // Colour by quality: each excavation mesh coloured per triangle by this
  // measure, with its colour bar; the meshes are shown even when results
  // exist (the results' walls are left out then).
  std::optional<QualityMeasure> quality;
  double aspect_ratio_limit = 3.0;
  // Event catalogues: spheres by size and colour attribute, filtered (event_layer.h).
  EventDisplayOptions events;
};

Scene scene_from_document(const core::Document& document, const SceneOptions& options = {});

// East, north and up in model coordinates for these axes.
AxisFrame axis_frame(const adit::Axes& axes);

}  // namespace adit::render
