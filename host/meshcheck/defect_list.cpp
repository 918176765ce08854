#include "meshcheck/defect_list.h"

#include "core/geometry/point_box.h"

#include "meshcheck/triangle_shape.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

namespace adit::core {
namespace {

// The frame's radius over the half-diagonal of what it frames: a little
// of the surroundings shows.
constexpr double kMargin = 1.25;

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

using Box = PointBox;

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

// Builds the rows; keeps per-surface boxes and node reaches it computes once.
class Builder {
 public:
  explicit Builder(const std::vector<TriangleSurface>& surfaces) : surfaces_(surfaces) {
    for (const TriangleSurface& s : surfaces) {
      Box b;
      for (Vec3 v : s.vertices) b.add(v);
      surface_boxes_.push_back(b);
      if (b.any) {
        model_.add(b.lo);
        model_.add(b.hi);
      }
    }
    // Something to see even around a point: a thousandth of the model.
    min_radius_ = model_.diagonal() * 0.5 > 0 ? 2e-3 * model_.diagonal() * 0.5 : 1.0;
  }

  std::string name(std::uint32_t surface) const {
    return "'" + (surface < surfaces_.size() ? surfaces_[surface].name : std::string("?")) + "'";
  }

  std::optional<Vec3> node(std::uint32_t surface, std::uint32_t index) const {
    if (surface >= surfaces_.size() || index >= surfaces_[surface].vertices.size()) return std::nullopt;
    const Vec3 p = surfaces_[surface].vertices[index];
    if (!finite(p)) return std::nullopt;
    return p;
  }

  // Frames `box` with some margin; a surface's box when it is empty.
  void frame(Defect& d, const Box& box) const {
    const Box& use = box.any ? box : (d.surface < surface_boxes_.size() && surface_boxes_[d.surface].any
                                          ? surface_boxes_[d.surface]
                                          : model_);
    d.location = use.centre();
    d.radius = std::max(kMargin * use.diagonal() * 0.5, min_radius_);
  }

  void frame_surface(Defect& d) const {
    const Box& use = d.surface < surface_boxes_.size() ? surface_boxes_[d.surface] : model_;
    d.location = use.centre();
    d.radius = std::max(kMargin * use.diagonal() * 0.5, min_radius_);
  }

  void add_triangle(Box& box, const MeshTriangleRef& t) const {
    if (t.surface >= surfaces_.size()) return;
    const TriangleSurface& s = surfaces_[t.surface];
    if (t.triangle >= s.triangles.size()) return;
    for (std::uint32_t v : s.triangles[t.triangle])
      if (auto p = node(t.surface, v)) box.add(*p);
  }

  // Longest edge at the node: its neighbourhood's size.
  double reach(std::uint32_t surface, std::uint32_t index) {
    if (surface >= surfaces_.size()) return 0;
    std::vector<double>& r = reaches_[surface];
    if (r.empty()) {
      const TriangleSurface& s = surfaces_[surface];
      r.assign(s.vertices.size(), 0.0);
      for (const Triangle& t : s.triangles)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = t[k], b = t[(k + 1) % 3];
          if (a >= r.size() || b >= r.size()) continue;
          const Vec3 e = s.vertices[b] - s.vertices[a];
          const double length = norm(e);
          if (!std::isfinite(length)) continue;
          r[a] = std::max(r[a], length);
          r[b] = std::max(r[b], length);
        }
    }
    return index < r.size() ? r[index] : 0;
  }

  double aspect_ratio(const MeshTriangleRef& t) const {
    if (t.surface >= surfaces_.size()) return 0;
    const TriangleSurface& s = surfaces_[t.surface];
    if (t.triangle >= s.triangles.size()) return 0;
    const Triangle& tri = s.triangles[t.triangle];
    for (std::uint32_t v : tri)
      if (v >= s.vertices.size()) return 0;
    return triangle_aspect_ratio(s.vertices[tri[0]], s.vertices[tri[1]], s.vertices[tri[2]]);
  }

  void ensure_reaches() { reaches_.resize(surfaces_.size()); }

 private:
  const std::vector<TriangleSurface>& surfaces_;
  std::vector<Box> surface_boxes_;
  Box model_;
  double min_radius_ = 1;
  std::vector<std::vector<double>> reaches_;
};

std::string edge_name(const Builder& b, const MeshEdge& e) {
  return b.name(e.surface) + " edge " + std::to_string(e.a) + "-" + std::to_string(e.b);
}

std::string triangle_name(const Builder& b, const MeshTriangleRef& t) {
  return b.name(t.surface) + " triangle " + std::to_string(t.triangle);
}

}  // namespace

const char* defect_kind_name(DefectKind kind) {
  switch (kind) {
    case DefectKind::OpenEdge: return "open boundaries";
    case DefectKind::NonmanifoldEdge: return "non-manifold edges";
    case DefectKind::InconsistentEdge: return "inconsistently oriented edges";
    case DefectKind::MisorientedSurface: return "misoriented surfaces";
    case DefectKind::Intersection: return "intersecting triangle pairs";
    case DefectKind::InvalidTriangle: return "invalid triangles";
    case DefectKind::NonfiniteNode: return "NaN / Inf nodes";
    case DefectKind::DegenerateTriangle: return "degenerate triangles";
    case DefectKind::DuplicateNode: return "duplicate nodes";
    case DefectKind::AspectRatio: return "triangles over the aspect-ratio limit";
  }
  return "defects";
}

std::size_t DefectList::total() const {
  std::size_t sum = 0;
  for (const DefectGroup& g : groups) sum += g.count;
  return sum;
}

DefectList defect_list(const MeshCheckReport& report, const std::vector<TriangleSurface>& surfaces,
                       const DefectListOptions& options) {
  Builder b(surfaces);
  b.ensure_reaches();
  DefectList list;
  // Adds up to rows_per_kind rows made by `make` from `items`.
  auto group = [&](DefectKind kind, std::size_t count, const auto& items, auto make) {
    if (count == 0 && items.empty()) return;
    DefectGroup g{kind, std::max(count, items.size()), 0};
    for (const auto& item : items) {
      if (g.listed >= options.rows_per_kind) break;
      Defect d;
      d.kind = kind;
      make(item, d);
      list.rows.push_back(std::move(d));
      ++g.listed;
    }
    list.groups.push_back(g);
  };

  auto edge_row = [&](const char* what) {
    return [&b, what](const MeshEdge& e, Defect& d) {
      d.surface = e.surface;
      d.edges = {e};
      d.text = edge_name(b, e) + " " + what;
      if (e.uses > 0) d.text += " (used by " + std::to_string(e.uses) + " triangle" + (e.uses == 1 ? ")" : "s)");
      Box box;
      for (std::uint32_t v : {e.a, e.b})
        if (auto p = b.node(e.surface, v)) box.add(*p);
      b.frame(d, box);
    };
  };
  // Open edges come one row per boundary: a hole's rim is one defect, and
  // a click frames and highlights the whole rim.
  group(DefectKind::OpenEdge, report.open_boundary_count, report.open_boundaries,
        [&](const OpenBoundary& boundary, Defect& d) {
          d.surface = boundary.surface;
          d.edges = boundary.edges;
          const std::size_t n = boundary.edges.size();
          d.text = b.name(boundary.surface) + (boundary.loop ? " has a hole: " : " has an open boundary: ") +
                   std::to_string(n) + " open edge" + (n == 1 ? "" : "s") + (boundary.loop ? " around nodes " : ", nodes ");
          const std::size_t shown = std::min<std::size_t>(boundary.nodes.size(), 6);
          for (std::size_t i = 0; i < shown; ++i) d.text += (i ? ", " : "") + std::to_string(boundary.nodes[i]);
          if (boundary.nodes.size() > shown) d.text += ", ...";
          Box box;
          for (std::uint32_t v : boundary.nodes)
            if (auto p = b.node(boundary.surface, v)) box.add(*p);
          b.frame(d, box);
        });
  group(DefectKind::NonmanifoldEdge, report.nonmanifold_edge_count, report.nonmanifold_edges,
        edge_row("is non-manifold"));
  group(DefectKind::InconsistentEdge, report.inconsistent_edge_count, report.inconsistent_edges,
        edge_row("joins triangles wound the same way"));

  group(DefectKind::MisorientedSurface, report.misoriented_surfaces.size(), report.misoriented_surfaces,
        [&](std::uint32_t surface, Defect& d) {
          d.surface = surface;
          d.whole_surface = true;
          d.text = b.name(surface) + ": normals point into the opening, not into the rock";
          b.frame_surface(d);
        });

  group(DefectKind::Intersection, report.intersecting_pair_count, report.intersecting_pairs,
        [&](const IntersectingPair& pair, Defect& d) {
          d.surface = pair.first.surface;
          d.triangles = {pair.first, pair.second};
          d.text = pair.first.surface == pair.second.surface
                       ? b.name(pair.first.surface) + " triangles " + std::to_string(pair.first.triangle) +
                             " and " + std::to_string(pair.second.triangle) + " intersect"
                       : triangle_name(b, pair.first) + " intersects " + triangle_name(b, pair.second);
          Box box;
          b.add_triangle(box, pair.first);
          b.add_triangle(box, pair.second);
          b.frame(d, box);
        });

  auto triangle_row = [&](const std::string& what) {
    return [&b, what](const MeshTriangleRef& t, Defect& d) {
      d.surface = t.surface;
      d.triangles = {t};
      d.text = triangle_name(b, t) + " " + what;
      Box box;
      b.add_triangle(box, t);
      b.frame(d, box);
    };
  };
  group(DefectKind::InvalidTriangle, report.invalid_count, report.invalid_triangles,
        triangle_row("uses a node number out of range"));
  group(DefectKind::NonfiniteNode, report.nonfinite_count, report.nonfinite_nodes,
        [&](const MeshNodeRef& n, Defect& d) {
          d.surface = n.surface;
          d.nodes = {n};
          d.text = b.name(n.surface) + " node " + std::to_string(n.node) + " has a NaN or infinite coordinate";
          b.frame_surface(d);
        });
  group(DefectKind::DegenerateTriangle, report.degenerate_count, report.degenerate_triangles,
        triangle_row("is degenerate (no area)"));
  group(DefectKind::DuplicateNode, report.duplicate_count, report.duplicate_nodes,
        [&](const DuplicateNodes& pair, Defect& d) {
          d.surface = pair.duplicate.surface;
          d.nodes = {pair.kept, pair.duplicate};
          d.text = b.name(pair.duplicate.surface) + " node " + std::to_string(pair.duplicate.node) +
                   " duplicates " +
                   (pair.kept.surface == pair.duplicate.surface ? std::string()
                                                                : b.name(pair.kept.surface) + " ") +
                   "node " + std::to_string(pair.kept.node);
          Box box;
          for (const MeshNodeRef& n : d.nodes)
            if (auto p = b.node(n.surface, n.node)) {
              const double r = 0.5 * b.reach(n.surface, n.node);
              box.add(*p - Vec3{r, r, r});
              box.add(*p + Vec3{r, r, r});
            }
          b.frame(d, box);
        });

  // Worst first: the rows a person fixes first.
  std::vector<RankedTriangle> over;
  for (const MeshTriangleRef& t : report.aspect_ratio_over_limit) over.push_back({t, b.aspect_ratio(t)});
  std::sort(over.begin(), over.end(), [](const RankedTriangle& x, const RankedTriangle& y) {
    if (x.value != y.value) return x.value > y.value;
    if (x.triangle.surface != y.triangle.surface) return x.triangle.surface < y.triangle.surface;
    return x.triangle.triangle < y.triangle.triangle;
  });
  const std::string limit = number(report.aspect_ratio_limit);
  group(DefectKind::AspectRatio, report.over_limit_count, over, [&](const RankedTriangle& r, Defect& d) {
    triangle_row("")(r.triangle, d);
    d.text = triangle_name(b, r.triangle) + ": aspect ratio " + number(r.value) + " (limit " + limit + ")";
  });
  return list;
}

}  // namespace adit::core
