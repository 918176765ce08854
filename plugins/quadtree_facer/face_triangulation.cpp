// The only translation unit of the facer that includes CGAL (slow to
// compile).
#include "face_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <limits>

namespace adit::facer {

namespace {

constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

struct NodeInfo {
  std::uint32_t index = kNoNode;
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<NodeInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: crossing constraints are allowed; CGAL splits them
// at their (constructed) crossing point.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

FaceMesh triangulate_face(const std::vector<Loop2>& loops, std::vector<Point2> nodes,
                          const std::vector<Point2>& interior) {
  FaceMesh mesh;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    handle[k] = cdt.insert(Cdt::Point(nodes[k].x, nodes[k].y));
    if (handle[k]->info().index == kNoNode) handle[k]->info().index = static_cast<std::uint32_t>(k);
  }
  for (const Loop2& loop : loops) {
    const std::size_t n = loop.node_ids.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto a = handle[loop.node_ids[i]], b = handle[loop.node_ids[(i + 1) % n]];
      if (a != b) cdt.insert_constraint(a, b);
    }
  }
  mesh.on_boundary.assign(nodes.size(), true);
  for (const Point2& p : interior) {
    const auto v = cdt.insert(Cdt::Point(p.x, p.y));
    if (v->info().index != kNoNode) continue;  // coincides with a node
    v->info().index = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back(p);
    mesh.on_boundary.push_back(false);
  }
  // Crossing points CGAL made while inserting constraints.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().index != kNoNode) continue;
    v->info().index = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back({v->point().x(), v->point().y()});
    mesh.on_boundary.push_back(true);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const std::array<std::uint32_t, 3> t{f->vertex(0)->info().index, f->vertex(1)->info().index,
                                         f->vertex(2)->info().index};
    const Point2 a = nodes[t[0]], b = nodes[t[1]], c = nodes[t[2]];
    // A flat sliver between nearly collinear boundary nodes (a subdivided
    // straight edge is not exactly straight in floating point) is dropped;
    // its neighbour then spans the kink, and the assembly splits it there.
    const double longest = std::max({std::hypot(b.x - a.x, b.y - a.y), std::hypot(c.x - b.x, c.y - b.y),
                                     std::hypot(a.x - c.x, a.y - c.y)});
    if (!(orient(a, b, c) > 1e-9 * longest * longest)) continue;
    const int code = region_code(loops, {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3});
    if (code == 0) continue;
    mesh.triangles.push_back(t);
    mesh.region.push_back(code);
  }
  mesh.nodes = std::move(nodes);
  return mesh;
}

FaceMesh retriangulate(const std::vector<Loop2>& loops, const FaceMesh& mesh) {
  std::vector<Point2> boundary, interior;
  std::size_t given = 0;  // boundary points given by the loops come first
  for (const Loop2& l : loops) given += l.points.size();
  boundary.assign(mesh.nodes.begin(), mesh.nodes.begin() + given);
  for (std::size_t v = given; v < mesh.nodes.size(); ++v) {
    if (!mesh.on_boundary[v]) interior.push_back(mesh.nodes[v]);
  }
  return triangulate_face(loops, boundary, interior);
}

void smooth(FaceMesh& mesh, int iterations) {
  const std::size_t n = mesh.nodes.size();
  std::vector<std::vector<std::uint32_t>> neighbours(n), incident(n);
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      incident[tri[k]].push_back(t);
      for (int m = 1; m < 3; ++m) neighbours[tri[k]].push_back(tri[(k + m) % 3]);
    }
  }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t v = 0; v < n; ++v) {
      if (mesh.on_boundary[v] || neighbours[v].empty()) continue;
      Point2 mean;
      for (std::uint32_t w : neighbours[v]) {
        mean.x += mesh.nodes[w].x / neighbours[v].size();
        mean.y += mesh.nodes[w].y / neighbours[v].size();
      }
      const Point2 old = mesh.nodes[v];
      mesh.nodes[v] = mean;
      for (std::uint32_t t : incident[v]) {
        const auto& tri = mesh.triangles[t];
        if (!(orient(mesh.nodes[tri[0]], mesh.nodes[tri[1]], mesh.nodes[tri[2]]) > 0)) {
          mesh.nodes[v] = old;  // would fold: keep the node where it was
          break;
        }
      }
    }
  }
}

}  // namespace adit::facer
