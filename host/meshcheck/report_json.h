// The check report as JSON (what `adit check --json` prints). Keys: closed,
// open_edges, nonmanifold_edges, inconsistent_edges, misoriented_surfaces,
// intersecting_pairs, degenerate_triangles, invalid_triangles,
// duplicate_nodes, nonfinite_nodes, max_aspect_ratio, min_angle_deg,
// aspect_ratio_limit, aspect_ratio_over_limit, worst_aspect_ratio,
// worst_min_angle, node_count, triangle_count, surface_count, counts, valid.
// Edges are [surface, node_a, node_b], triangles [surface, triangle], nodes
// [surface, node] (0-based).
#pragma once

#include "meshcheck/mesh_check.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace adit::core {

nlohmann::json report_to_json(const MeshCheckReport& report,
                              const std::vector<std::string>& surface_names = {});

}  // namespace adit::core
