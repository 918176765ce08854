// Welding the parts of one opening into one conforming surface.
//
//   weld_parts     concatenates parts, merging nodes closer than a tolerance
//                  (deterministic: the first node met is kept)
//   repair_t_junctions  splits a triangle whose open edge has another open
//                  edge's node lying on it (a facer adds crossing points of
//                  intersecting boundaries; the adjoining part must follow)
//   orient_outward makes each connected piece consistently oriented, then
//                  outward (positive enclosed volume) when it is closed
#pragma once

#include <adit/geometry.h>

#include <cstddef>
#include <vector>

namespace adit::core {

// Bounding-box diagonal of all parts' nodes.
double model_size(const std::vector<TriangleSurface>& parts);

// Weld tolerance for a model of this size: 1e-7 of it (0.01 mm for a 100 m
// opening), far below any element yet far above rounding at 1e6 m offsets.
double weld_tolerance(double model_size);

// Nodes within `tolerance` become one; triangles that collapse are dropped,
// and so is a triangle repeating another's nodes. Fields are not carried.
TriangleSurface weld_parts(const std::vector<TriangleSurface>& parts, double tolerance,
                           std::size_t* merged_nodes = nullptr);

// Returns the number of triangles split.
std::size_t repair_t_junctions(TriangleSurface& surface, double tolerance);

// Returns the number of triangles reversed; `reversed` (when given) gets
// one flag per triangle.
std::size_t orient_outward(TriangleSurface& surface, std::vector<bool>* reversed = nullptr);

}  // namespace adit::core
