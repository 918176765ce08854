#include "meshcheck/report_json.h"

namespace adit::core {

namespace {
using nlohmann::json;

json edges(const std::vector<MeshEdge>& list) {
  json out = json::array();
  for (const MeshEdge& e : list) out.push_back({e.surface, e.a, e.b});
  return out;
}
json triangles(const std::vector<MeshTriangleRef>& list) {
  json out = json::array();
  for (const MeshTriangleRef& t : list) out.push_back({t.surface, t.triangle});
  return out;
}
json ranked(const std::vector<RankedTriangle>& list) {
  json out = json::array();
  for (const RankedTriangle& r : list)
    out.push_back({{"triangle", {r.triangle.surface, r.triangle.triangle}}, {"value", r.value}});
  return out;
}
}  // namespace

json report_to_json(const MeshCheckReport& r, const std::vector<std::string>& surface_names) {
  json pairs = json::array();
  for (const IntersectingPair& p : r.intersecting_pairs)
    pairs.push_back({{p.first.surface, p.first.triangle}, {p.second.surface, p.second.triangle}});
  json duplicates = json::array();
  for (const DuplicateNodes& d : r.duplicate_nodes)
    duplicates.push_back({{d.kept.surface, d.kept.node}, {d.duplicate.surface, d.duplicate.node}});
  json boundaries = json::array();
  for (const OpenBoundary& b : r.open_boundaries)
    boundaries.push_back({{"surface", b.surface}, {"loop", b.loop}, {"edge_count", b.edges.size()}, {"nodes", b.nodes}});
  json nonfinite = json::array();
  for (const MeshNodeRef& n : r.nonfinite_nodes) nonfinite.push_back({n.surface, n.node});
  json out = {
      {"valid", r.valid()},
      {"closed", r.closed},
      {"open_edges", edges(r.open_edges)},
      {"open_boundaries", boundaries},
      {"nonmanifold_edges", edges(r.nonmanifold_edges)},
      {"inconsistent_edges", edges(r.inconsistent_edges)},
      {"misoriented_surfaces", r.misoriented_surfaces},
      {"intersections_checked", r.intersections_checked},
      {"intersecting_pairs", pairs},
      {"degenerate_triangles", triangles(r.degenerate_triangles)},
      {"invalid_triangles", triangles(r.invalid_triangles)},
      {"duplicate_nodes", duplicates},
      {"nonfinite_nodes", nonfinite},
      {"max_aspect_ratio", r.max_aspect_ratio},
      {"min_angle_deg", r.min_angle_deg},
      {"aspect_ratio_limit", r.aspect_ratio_limit},
      {"aspect_ratio_over_limit", triangles(r.aspect_ratio_over_limit)},
      {"worst_aspect_ratio", ranked(r.worst_aspect_ratio)},
      {"worst_min_angle", ranked(r.worst_min_angle)},
      {"node_count", r.node_count},
      {"triangle_count", r.triangle_count},
      {"surface_count", r.surface_count},
      {"counts",
       {{"open_edges", r.open_edge_count},
        {"open_boundaries", r.open_boundary_count},
        {"nonmanifold_edges", r.nonmanifold_edge_count},
        {"inconsistent_edges", r.inconsistent_edge_count},
        {"intersecting_pairs", r.intersecting_pair_count},
        {"degenerate_triangles", r.degenerate_count},
        {"invalid_triangles", r.invalid_count},
        {"duplicate_nodes", r.duplicate_count},
        {"nonfinite_nodes", r.nonfinite_count},
        {"aspect_ratio_over_limit", r.over_limit_count}}}};
  if (!surface_names.empty()) out["surfaces"] = surface_names;
  return out;
}

}  // namespace adit::core
