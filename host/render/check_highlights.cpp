#include "render/check_highlights.h"

#include "render/shapes.h"
#include "render/surface_mesh.h"

#include "core/geometry/point_box.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace adit::render {
namespace {

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Looks up corners safely: defects point at broken data by nature.
class Corners {
 public:
  explicit Corners(const std::vector<TriangleSurface>& surfaces) : surfaces_(surfaces) {
    core::PointBox box;
    for (const TriangleSurface& s : surfaces)
      for (Vec3 v : s.vertices) box.add(v);
    diagonal_ = box.diagonal() > 0 ? box.diagonal() : 1.0;
  }
  double diagonal() const { return diagonal_; }

  std::optional<Vec3> node(std::uint32_t surface, std::uint32_t index) const {
    if (surface >= surfaces_.size() || index >= surfaces_[surface].vertices.size()) return std::nullopt;
    const Vec3 p = surfaces_[surface].vertices[index];
    if (!finite(p)) return std::nullopt;
    return p;
  }
  bool triangle(const core::MeshTriangleRef& t, Vec3 (&out)[3]) const {
    if (t.surface >= surfaces_.size() || t.triangle >= surfaces_[t.surface].triangles.size()) return false;
    for (int k = 0; k < 3; ++k) {
      const auto p = node(t.surface, surfaces_[t.surface].triangles[t.triangle][k]);
      if (!p) return false;
      out[k] = *p;
    }
    return true;
  }
  const TriangleSurface* surface(std::uint32_t index) const {
    return index < surfaces_.size() ? &surfaces_[index] : nullptr;
  }

  // Sum of the unit normals of the triangles on edge a-b (zero when none):
  // which way is off the surface there.
  Vec3 edge_normal(std::uint32_t surface, std::uint32_t a, std::uint32_t b) {
    if (surface >= surfaces_.size()) return {};
    auto& users = edge_users_[surface];
    const TriangleSurface& s = surfaces_[surface];
    if (users.empty())
      for (std::uint32_t t = 0; t < s.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) users.emplace(edge_key(s.triangles[t][k], s.triangles[t][(k + 1) % 3]), t);
    Vec3 sum{0, 0, 0};
    const auto [first, last] = users.equal_range(edge_key(a, b));
    for (auto it = first; it != last; ++it) {
      Vec3 c[3];
      if (!triangle({surface, it->second}, c)) continue;
      const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
      const double len = norm(n);
      if (len > 0) sum = sum + (1.0 / len) * n;
    }
    return sum;
  }

 private:
  static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
  }
  const std::vector<TriangleSurface>& surfaces_;
  double diagonal_ = 1;
  std::map<std::uint32_t, std::multimap<std::uint64_t, std::uint32_t>> edge_users_;
};

void add_segment(RenderMesh& lines, Vec3 a, Vec3 b) {
  const auto first = std::uint32_t(lines.positions.size());
  lines.positions.insert(lines.positions.end(), {a, b});
  lines.indices.insert(lines.indices.end(), {first, first + 1});
}

// The triangle lifted by `lift` along its normal, on both sides, so the
// overlay shows from outside and from inside the opening.
void add_lifted_triangle(RenderMesh& mesh, const Vec3 (&c)[3], double lift) {
  const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
  const double len = norm(n);
  const Vec3 unit = len > 0 ? (1.0 / len) * n : Vec3{0, 0, 0};
  for (double side : {1.0, -1.0}) {
    const auto first = std::uint32_t(mesh.positions.size());
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(c[k] + (side * lift) * unit);
      mesh.normals.push_back(len > 0 ? side * unit : Vec3{0, 0, 1});
    }
    if (side > 0)
      mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2});
    else
      mesh.indices.insert(mesh.indices.end(), {first, first + 2, first + 1});
  }
}

struct Highlight {
  RenderMesh lines, triangles;
  GlyphSet nodes;
};

void add_defect(Highlight& h, const core::Defect& d, Corners& corners, double lift, double cube, bool selected) {
  for (const core::MeshEdge& e : d.edges) {
    const auto a = corners.node(e.surface, e.a), b = corners.node(e.surface, e.b);
    if (!a || !b) continue;
    // Lifted off the surface on both sides, like the triangles, so a
    // half-transparent surface through the edge does not cover it.
    const Vec3 n = corners.edge_normal(e.surface, e.a, e.b);
    const double len = norm(n);
    if (!(len > 0)) {
      add_segment(h.lines, *a, *b);
      continue;
    }
    const Vec3 off = (lift / len) * n;
    add_segment(h.lines, *a + off, *b + off);
    add_segment(h.lines, *a - off, *b - off);
  }
  for (const core::MeshTriangleRef& t : d.triangles) {
    Vec3 c[3];
    if (!corners.triangle(t, c)) continue;
    const std::size_t first = h.triangles.positions.size();
    add_lifted_triangle(h.triangles, c, lift);
    // Outlines of both lifted copies keep a triangle visible edge-on.
    if (selected)
      for (std::size_t copy = 0; copy < 2; ++copy)
        for (std::size_t k = 0; k < 3; ++k)
          add_segment(h.lines, h.triangles.positions[first + 3 * copy + k],
                      h.triangles.positions[first + 3 * copy + (k + 1) % 3]);
  }
  for (const core::MeshNodeRef& n : d.nodes)
    if (const auto p = corners.node(n.surface, n.node))
      h.nodes.instances.push_back({*p, {Vec3{cube, 0, 0}, Vec3{0, cube, 0}, Vec3{0, 0, cube}}, 0.0f});
  if (selected && d.whole_surface) {
    // Normals from the triangle centres, a third of each triangle's size
    // long; at most about 4000 of them, spread over the surface.
    const TriangleSurface* s = corners.surface(d.surface);
    if (!s) return;
    const std::size_t step = std::max<std::size_t>(1, s->triangles.size() / 4000);
    for (std::size_t t = 0; t < s->triangles.size(); t += step) {
      Vec3 c[3];
      if (!corners.triangle({d.surface, std::uint32_t(t)}, c)) continue;
      const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
      const double len = norm(n);
      if (!(len > 0)) continue;
      const Vec3 centre = (1.0 / 3.0) * (c[0] + c[1] + c[2]);
      const double size = std::max({norm(c[1] - c[0]), norm(c[2] - c[1]), norm(c[0] - c[2])});
      add_segment(h.lines, centre, centre + (size / (3.0 * len)) * n);
    }
  }
}

void append(std::vector<SceneLayer>& layers, Highlight& h, const std::string& name, glm::vec3 colour,
            float line_width) {
  // One plain-coloured layer of each kind that has something to show.
  auto plain_layer = [&](const char* what, LayerKind kind) -> SceneLayer& {
    SceneLayer& layer = layers.emplace_back();
    layer.name = name + " " + what;
    layer.kind = kind;
    layer.style.use_scalars = false;
    layer.style.colour = colour;
    return layer;
  };
  if (!h.triangles.indices.empty()) plain_layer("triangles", LayerKind::Triangles).mesh = std::move(h.triangles);
  if (!h.lines.indices.empty()) {
    SceneLayer& layer = plain_layer("edges", LayerKind::Lines);
    layer.mesh = std::move(h.lines);
    layer.style.lit = false;
    layer.style.line_width = line_width;
  }
  if (!h.nodes.instances.empty()) {
    SceneLayer& layer = plain_layer("nodes", LayerKind::Glyphs);
    layer.glyphs = std::move(h.nodes);
    layer.glyphs.shape = surface_render_mesh(box_surface({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
  }
}

}  // namespace

std::vector<SceneLayer> check_highlight_layers(const core::DefectList& defects,
                                               const std::vector<TriangleSurface>& surfaces,
                                               std::optional<std::size_t> selected,
                                               const CheckHighlightColours& colours) {
  Corners corners(surfaces);
  // A thousandth of the model: clear of the surface's depth, too small to see.
  const double lift = 1e-3 * corners.diagonal();
  const double cube = 1e-2 * corners.diagonal();
  Highlight edges, shapes, chosen;
  for (std::size_t i = 0; i < defects.rows.size(); ++i) {
    const core::Defect& d = defects.rows[i];
    if (selected && *selected == i) {
      add_defect(chosen, d, corners, 1.5 * lift, 1.6 * cube, true);
      continue;
    }
    // Edge defects in one colour, triangle and node defects in the other.
    add_defect(d.edges.empty() ? shapes : edges, d, corners, lift, cube, false);
  }
  std::vector<SceneLayer> layers;
  append(layers, shapes, "mesh check", colours.triangles, 3.0f);
  append(layers, edges, "mesh check", colours.edges, 4.0f);
  append(layers, chosen, "mesh check selected", colours.selected, 6.0f);
  return layers;
}

}  // namespace adit::render
