// What a mesh check shows over the scene: every listed defect's edges as
// thick bright lines, its triangles as an overlay lifted a little off the
// surface (so it is not hidden in the surface's own depth), its nodes as
// small cubes; the selected defect in a second colour, thicker, and for a
// surface whose normals point the wrong way, short lines along its normals.
#pragma once

#include "meshcheck/defect_list.h"
#include "render/scene.h"

#include <adit/geometry.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace adit::render {

struct CheckHighlightColours {
  glm::vec3 edges{1.0f, 0.15f, 0.75f};     // magenta: open, non-manifold, flipped edges
  glm::vec3 triangles{1.0f, 0.42f, 0.08f}; // orange: intersecting, degenerate, poor shape
  glm::vec3 selected{1.0f, 0.95f, 0.2f};   // yellow
};

// `surfaces` are the ones the defect list was made of. Layers with nothing
// in them are left out; all are named "mesh check ...".
std::vector<SceneLayer> check_highlight_layers(const core::DefectList& defects,
                                               const std::vector<TriangleSurface>& surfaces,
                                               std::optional<std::size_t> selected,
                                               const CheckHighlightColours& colours = {});

}  // namespace adit::render
