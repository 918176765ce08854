// Checks that excavation surfaces are fit for the boundary-element solver:
// closed (every edge shared by exactly two triangles with opposite
// directions), oriented from the opening into the rock (outward of each
// closed surface: positive signed volume), free of intersections within and
// between surfaces, and well shaped.
//
// Aspect ratio of a triangle: sqrt(3) L^2 / (4 A), L the longest edge, A the
// area; that is the longest edge over the altitude onto it, scaled so an
// equilateral triangle scores 1. The two triangles of a 3:1 rectangle score
// 2.89, so the thesis's 3:1 rule and the default limit 3 agree.
#pragma once

#include <adit/geometry.h>
#include <adit/progress.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace adit::core {

struct MeshEdge {
  std::uint32_t surface = 0;
  std::uint32_t a = 0, b = 0;  // node indices, a < b
  std::uint32_t uses = 0;      // triangles using the edge
};

struct MeshTriangleRef {
  std::uint32_t surface = 0;
  std::uint32_t triangle = 0;
};

struct MeshNodeRef {
  std::uint32_t surface = 0;
  std::uint32_t node = 0;
};

// Open edges of one surface joined where they share nodes: the rim of a
// hole, the border of an open sheet, or holes that touch at a node.
struct OpenBoundary {
  std::uint32_t surface = 0;
  // All its open edges; for a loop in walking order (each edge's second
  // node, in walking direction, starts the next).
  std::vector<MeshEdge> edges;
  std::vector<std::uint32_t> nodes;  // for a loop: in walking order, each once
  bool loop = false;  // one simple closed loop (every node on two of its edges)
};

struct IntersectingPair {
  MeshTriangleRef first, second;
};

struct DuplicateNodes {
  MeshNodeRef kept, duplicate;
};

struct RankedTriangle {
  MeshTriangleRef triangle;
  double value = 0;  // aspect ratio or minimum angle in degrees
};

struct MeshCheckOptions {
  double max_aspect_ratio = 3.0;
  // Nodes closer than this fraction of the model's bounding-box diagonal
  // are reported as duplicates.
  double duplicate_relative_tolerance = 1e-9;
  bool check_intersections = true;
  std::size_t worst_count = 10;  // worst elements listed per statistic
  std::size_t list_limit = 1000; // longest list kept per defect (counts stay exact)
};

struct MeshCheckReport {
  std::size_t node_count = 0, triangle_count = 0, surface_count = 0;

  bool closed = true;  // no open and no non-manifold edges
  std::vector<MeshEdge> open_edges, nonmanifold_edges;
  std::vector<OpenBoundary> open_boundaries;  // ordered by surface, then lowest node
  std::vector<MeshEdge> inconsistent_edges;  // two uses in the same direction
  std::vector<std::uint32_t> misoriented_surfaces;
  std::vector<IntersectingPair> intersecting_pairs;
  std::vector<MeshTriangleRef> degenerate_triangles;
  std::vector<MeshTriangleRef> invalid_triangles;  // index out of range
  std::vector<DuplicateNodes> duplicate_nodes;
  std::vector<MeshNodeRef> nonfinite_nodes;

  double max_aspect_ratio = 0;
  double min_angle_deg = 0;
  double aspect_ratio_limit = 3.0;
  std::vector<MeshTriangleRef> aspect_ratio_over_limit;
  std::vector<RankedTriangle> worst_aspect_ratio, worst_min_angle;

  // Exact totals, also when a list above was cut at list_limit.
  std::size_t open_boundary_count = 0;
  std::size_t open_edge_count = 0, nonmanifold_edge_count = 0, inconsistent_edge_count = 0,
              intersecting_pair_count = 0, degenerate_count = 0, duplicate_count = 0,
              nonfinite_count = 0, invalid_count = 0, over_limit_count = 0;

  bool intersections_checked = false;
  bool valid() const;
};

MeshCheckReport check_mesh(const std::vector<TriangleSurface>& surfaces,
                           const MeshCheckOptions& options = {});
// The same with progress reports; throws adit::Cancelled soon after
// progress.cancelled() turns true (the intersection test, the long part,
// looks every few thousand triangle pairs).
MeshCheckReport check_mesh(const std::vector<TriangleSurface>& surfaces, const MeshCheckOptions& options,
                           Progress& progress);

// Reorients each surface so that its triangles agree across shared edges and
// each closed connected part has positive signed volume (normals from the
// opening into the rock). Returns the number of triangles flipped.
std::size_t orient_into_rock(std::vector<TriangleSurface>& surfaces);

}  // namespace adit::core
