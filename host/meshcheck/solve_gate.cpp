#include "meshcheck/solve_gate.h"

#include <algorithm>
#include <cstdio>
#include <cstddef>
#include <functional>

namespace adit::core {

namespace {

constexpr std::size_t kExamplesPerDefect = 3;

std::string surface_name(const std::vector<TriangleSurface>& surfaces, std::uint32_t index) {
  if (index < surfaces.size() && !surfaces[index].name.empty()) return "'" + surfaces[index].name + "'";
  return "surface " + std::to_string(index);
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string plural(std::size_t count, const std::string& one, const std::string& many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

// Adds "<what>, e.g. <a>; <b>; <c>" when count > 0. Examples are listed in
// report order; the count is the exact total even when the list was cut.
template <class Item>
void add_defect(std::vector<std::string>& lines, std::size_t count, const std::string& what,
                const std::vector<Item>& examples, const std::function<std::string(const Item&)>& text) {
  if (count == 0) return;
  std::string line = what;
  const std::size_t shown = std::min(examples.size(), kExamplesPerDefect);
  for (std::size_t i = 0; i < shown; ++i) line += (i == 0 ? ", e.g. " : "; ") + text(examples[i]);
  if (count > shown) line += (shown ? "; " : ": ") + std::to_string(count - shown) + " more";
  lines.push_back(line);
}

}  // namespace

DefectiveMesh::DefectiveMesh(std::vector<std::string> lines)
    : Error([&] {
        std::string text = "the excavation mesh is not fit to solve (";
        text += plural(lines.size(), "defect", "defects") + "; 'adit check' lists them all):";
        for (const std::string& line : lines) text += "\n  " + line;
        return text;
      }()),
      lines_(std::move(lines)) {}

bool fit_to_solve(const MeshCheckReport& r) {
  return r.closed && r.inconsistent_edge_count == 0 && r.misoriented_surfaces.empty() &&
         r.intersecting_pair_count == 0 && r.degenerate_count == 0 && r.duplicate_count == 0 &&
         r.nonfinite_count == 0 && r.invalid_count == 0 && r.triangle_count > 0;
}

std::vector<std::string> solve_defects(const MeshCheckReport& r,
                                       const std::vector<TriangleSurface>& surfaces) {
  auto name = [&](std::uint32_t s) { return surface_name(surfaces, s); };
  auto edge = [&](const MeshEdge& e) {
    return name(e.surface) + " nodes " + std::to_string(e.a) + "-" + std::to_string(e.b);
  };
  auto triangle = [&](const MeshTriangleRef& t) {
    return name(t.surface) + " triangle " + std::to_string(t.triangle);
  };
  std::vector<std::string> lines;
  if (r.triangle_count == 0) lines.push_back("no triangles to analyse");
  add_defect<OpenBoundary>(
      lines, r.open_boundary_count,
      plural(r.open_boundary_count, "hole or open boundary", "holes or open boundaries") +
          " (the surface must be closed)",
      r.open_boundaries, [&](const OpenBoundary& b) {
        return name(b.surface) + (b.loop ? " hole of " : " open boundary of ") +
               plural(b.edges.size(), "edge", "edges") + " at node " +
               std::to_string(b.nodes.empty() ? 0 : b.nodes.front());
      });
  add_defect<MeshEdge>(lines, r.nonmanifold_edge_count,
                       plural(r.nonmanifold_edge_count, "non-manifold edge", "non-manifold edges") +
                           " (used by more than two triangles)",
                       r.nonmanifold_edges, edge);
  add_defect<MeshEdge>(lines, r.inconsistent_edge_count,
                       plural(r.inconsistent_edge_count, "inconsistently oriented edge",
                              "inconsistently oriented edges") +
                           " (a flipped triangle)",
                       r.inconsistent_edges, edge);
  add_defect<std::uint32_t>(lines, r.misoriented_surfaces.size(),
                            plural(r.misoriented_surfaces.size(), "inside-out surface",
                                   "inside-out surfaces") +
                                " (normals must point from the opening into the rock)",
                            r.misoriented_surfaces, name);
  add_defect<IntersectingPair>(
      lines, r.intersecting_pair_count,
      plural(r.intersecting_pair_count, "intersecting triangle pair", "intersecting triangle pairs"),
      r.intersecting_pairs, [&](const IntersectingPair& p) {
        return triangle(p.first) + " x " + triangle(p.second);
      });
  add_defect<MeshTriangleRef>(lines, r.degenerate_count,
                              plural(r.degenerate_count, "degenerate triangle", "degenerate triangles"),
                              r.degenerate_triangles, triangle);
  add_defect<MeshTriangleRef>(
      lines, r.invalid_count,
      plural(r.invalid_count, "triangle", "triangles") + " with a node index out of range",
      r.invalid_triangles, triangle);
  add_defect<DuplicateNodes>(lines, r.duplicate_count,
                             plural(r.duplicate_count, "duplicate node", "duplicate nodes"),
                             r.duplicate_nodes, [&](const DuplicateNodes& d) {
                               return name(d.duplicate.surface) + " node " +
                                      std::to_string(d.duplicate.node) + " at node " +
                                      std::to_string(d.kept.node);
                             });
  add_defect<MeshNodeRef>(lines, r.nonfinite_count,
                          plural(r.nonfinite_count, "node", "nodes") + " with NaN or Inf coordinates",
                          r.nonfinite_nodes, [&](const MeshNodeRef& n) {
                            return name(n.surface) + " node " + std::to_string(n.node);
                          });
  return lines;
}

std::vector<std::string> refuse_defective_meshes(const std::vector<TriangleSurface>& surfaces,
                                                 Progress& progress) {
  progress.check();
  const MeshCheckReport report = check_mesh(surfaces, MeshCheckOptions{}, progress);
  if (!fit_to_solve(report)) throw DefectiveMesh(solve_defects(report, surfaces));
  std::vector<std::string> warnings;
  if (report.over_limit_count > 0)
    warnings.push_back(plural(report.over_limit_count, "triangle has", "triangles have") +
                       " an aspect ratio over " + short_number(report.aspect_ratio_limit) +
                       " (worst " + short_number(report.max_aspect_ratio) +
                       "): stresses near them are less accurate");
  return warnings;
}

}  // namespace adit::core
