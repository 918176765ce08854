// Building an excavation's surface from its recipe: each part's mesher runs
// on its polylines, facer parts first have their boundaries conformed to
// the parts built before them (boundary_conform.h), and the parts are
// welded into one surface, T-junctions at crossing boundaries repaired and
// the result oriented outward (into the rock).
#pragma once

#include "core/model/model.h"

#include <adit/mesher.h>
#include <adit/progress.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace adit::core {

// Creates the mesher with the given component id (throws adit::Error
// naming it when there is none); the command line uses the plugin registry.
using MesherFactory = std::function<std::shared_ptr<const Mesher>(const std::string& id)>;

// The component id whose parts are conformed to the parts before them.
constexpr const char* kFacerId = "adit.mesher.quadtree_facer";

struct ExcavationMesh {
  TriangleSurface surface;         // named after the excavation
  std::size_t merged_nodes = 0;    // welded across parts
  std::size_t split_triangles = 0;  // T-junction repairs
  std::size_t flipped_triangles = 0;
  // Parts whose triangles mostly had to be reversed (a recipe's orientation
  // parameter is the wrong way round), e.g. "part 3 'roof' was reversed".
  std::vector<std::string> notes;
};

// A boundary reference's input is the open boundary loops of the earlier
// part's triangles as welded, through its very nodes (so not conformed
// again), running against that part's triangles: a facer with
// rock_direction "right-hand" then continues the part's orientation. The
// loops take the layer of that part's first polyline.
// Throws adit::Error prefixed with "excavation 'NAME' part K (plugin): ",
// and for a boundary reference naming no single earlier part, or one with
// no open boundary, with the key ("boundary_of": "PART") too.
ExcavationMesh build_excavation(const Model& model, const ExcavationSpec& excavation, const MesherFactory& meshers,
                                Progress& progress);

}  // namespace adit::core
