// A mesh-check report as rows a person can go through one by one: each
// defect with a sentence naming the surface and the triangle or node
// numbers, a point and radius to frame it in a view, and the edges,
// triangles and nodes to highlight. Rows come grouped by kind, most serious
// first; each kind keeps its exact count even when its rows are capped.
#pragma once

#include "meshcheck/mesh_check.h"

#include <adit/geometry.h>

#include <cstddef>
#include <string>
#include <vector>

namespace adit::core {

enum class DefectKind {
  OpenEdge,
  NonmanifoldEdge,
  InconsistentEdge,
  MisorientedSurface,
  Intersection,
  InvalidTriangle,
  NonfiniteNode,
  DegenerateTriangle,
  DuplicateNode,
  AspectRatio,
};

// "open edges", "intersecting pairs", ... (plural, for group headings)
const char* defect_kind_name(DefectKind kind);

struct Defect {
  DefectKind kind = DefectKind::OpenEdge;
  std::uint32_t surface = 0;  // the first surface involved
  std::string text;           // "'stope' has a hole: 3 open edges around nodes 4, 9, 17"
  Vec3 location;              // centre of what to look at (always finite)
  double radius = 1;          // how much around it to show (> 0)
  std::vector<MeshEdge> edges;
  std::vector<MeshTriangleRef> triangles;
  std::vector<MeshNodeRef> nodes;
  bool whole_surface = false;  // the defect is the surface as a whole
};

struct DefectGroup {
  DefectKind kind;
  std::size_t count = 0;   // exact, from the report
  std::size_t listed = 0;  // rows of this kind in DefectList::rows
};

struct DefectList {
  std::vector<Defect> rows;          // grouped by kind in DefectKind order
  std::vector<DefectGroup> groups;   // kinds with a count above 0, same order
  std::size_t total() const;         // sum of the exact counts
};

struct DefectListOptions {
  std::size_t rows_per_kind = 200;
};

// `surfaces` are the ones the report was made of (names and coordinates
// come from them). Aspect-ratio rows are sorted worst first.
DefectList defect_list(const MeshCheckReport& report, const std::vector<TriangleSurface>& surfaces,
                       const DefectListOptions& options = {});

}  // namespace adit::core
