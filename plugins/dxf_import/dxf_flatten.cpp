#include "dxf_flatten.h"

#include "ellipse.h"
#include "fit_interpolation.h"
#include "line_chains.h"
#include "nurbs.h"
#include "transform.h"

#include <adit/error.h>
#include <adit/viz/vertex_welder.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace adit::dxf {

namespace {

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct LayerMesh {
  viz::VertexWelder welder;
  TriangleSurface surface;
};

// Where an entity lands: the map to WCS of the model and the layer that
// entities on layer "0" inherit from the insert (DXF rule).
struct Placement {
  Affine to_world;
  std::string inherited_layer;  // empty at model level
  double stretch = 1;           // to_world.max_stretch(), for chord tolerances
};

class Flattener {
 public:
  Flattener(const std::string& label, const DxfDrawing& drawing, const FlattenOptions& options,
            Progress& progress)
      : label_(label), drawing_(drawing), options_(options), progress_(progress) {}

  ImportedData run() {
    Placement top{Affine{}, "", 1.0};
    place(drawing_.model_space, top, 0);
    ImportedData data;
    data.polylines = std::move(polylines_);
    double extent = 0;
    for (const Piece& p : pieces_)
      for (const Vec3& v : p.points) extent = std::max({extent, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    // Ends drawn with snapping coincide to rounding: 1e-9 of the coordinate size.
    auto chains = join_pieces(pieces_, 1e-9 * std::max(extent, 1.0));
    data.polylines.insert(data.polylines.end(), chains.begin(), chains.end());
    for (const std::string& layer : mesh_order_) {
      LayerMesh& mesh = meshes_[layer];
      mesh.surface.vertices = mesh.welder.take_vertices();
      mesh.surface.name = layer;
      mesh.surface.layer = layer;
      if (!mesh.surface.triangles.empty()) data.surfaces.push_back(std::move(mesh.surface));
    }
    for (const auto& [type, count] : drawing_.skipped)
      data.warnings.push_back(label_ + ": " + std::to_string(count) + " " + type +
                              (count == 1 ? " entity" : " entities") + " not imported");
    if (degenerate_faces_)
      data.warnings.push_back(label_ + ": skipped " + std::to_string(degenerate_faces_) +
                              " faces without area (repeated corners)");
    data.warnings.insert(data.warnings.end(), warnings_.begin(), warnings_.end());
    return data;
  }

 private:
  [[noreturn]] void fail(const EntityTag& tag, const std::string& message) const {
    throw Error(label_ + ": " + tag.describe() + ": " + message);
  }
  std::string layer_of(const EntityTag& tag, const Placement& at) const {
    return tag.layer == "0" && !at.inherited_layer.empty() ? at.inherited_layer : tag.layer;
  }
  std::string name_of(const EntityTag& tag) const {
    return tag.type + (tag.handle.empty() ? " at line " + std::to_string(tag.line) : " " + tag.handle);
  }
  Vec3 world(const Placement& at, const Affine& local, Vec3 p, const EntityTag& tag) {
    Vec3 w = at.to_world.apply(local.apply(p));
    if (!finite(w)) fail(tag, "a coordinate overflows when placed (not a finite number)");
    if (++points_ > options_.max_points)
      throw Error(label_ + ": the drawing expands to more than " + std::to_string(options_.max_points) +
                  " points (block inserts and arrays); refused");
    if ((points_ & 0xFFFF) == 0) progress_.check();
    return w;
  }
  ArcSampling sampling_at(const Placement& at) const {
    ArcSampling s = options_.sampling;
    if (at.stretch > 0) s.tolerance /= at.stretch;  // tolerance holds in world units
    return s;
  }

  void place(const DxfEntities& entities, const Placement& at, int depth) {
    for (const DxfPolyline& p : entities.polylines) place_polyline(p, at);
    for (const DxfLine& l : entities.lines) {
      Piece piece{layer_of(l.tag, at), name_of(l.tag), {world(at, Affine{}, l.a, l.tag), world(at, Affine{}, l.b, l.tag)}};
      if (!(piece.points[0] == piece.points[1])) pieces_.push_back(std::move(piece));
    }
    for (const DxfArc& a : entities.arcs) place_arc(a, at);
    for (const DxfEllipse& e : entities.ellipses) place_ellipse(e, at);
    for (const DxfSpline& s : entities.splines) place_spline(s, at);
    for (const DxfFace& f : entities.faces) place_face(f, at);
    for (const DxfInsert& i : entities.inserts) place_insert(i, at, depth);
  }

  void place_polyline(const DxfPolyline& p, const Placement& at) {
    if (p.flags & 64) return place_polyface(p, at);
    if (p.flags & 16) return place_polygon_mesh(p, at);
    const bool three_d = (p.flags & 8) != 0;
    std::vector<DxfVertex> vertices;
    for (const DxfVertex& v : p.vertices)
      if (!(v.flags & 16)) vertices.push_back(v);  // spline frame control points are not on the curve
    if (vertices.empty()) return;
    const Affine ocs = three_d ? Affine{} : Affine::ocs_to_wcs(p.extrusion);
    bool closed = (p.flags & 1) != 0;
    // 2-D: the vertices are OCS x, y at the polyline's elevation. Some
    // mining exports (Kirra2D, Vulcan) put a per-vertex z there instead:
    // a non-zero vertex z is taken as is.
    auto local = [&](const DxfVertex& v) {
      return three_d ? v.point : Vec3{v.point.x, v.point.y, v.point.z != 0 ? v.point.z : p.elevation};
    };
    const ArcSampling sampling = sampling_at(at);
    Polyline out;
    out.layer = layer_of(p.tag, at);
    out.name = name_of(p.tag);
    const std::size_t segments = closed ? vertices.size() : vertices.size() - 1;
    // consecutive repeats (zero-length segments) carry no geometry
    auto push = [&](Vec3 q) {
      if (out.points.empty() || !(out.points.back() == q)) out.points.push_back(q);
    };
    push(world(at, ocs, local(vertices[0]), p.tag));
    for (std::size_t i = 0; i < segments; ++i) {
      const DxfVertex& a = vertices[i];
      const DxfVertex& b = vertices[(i + 1) % vertices.size()];
      if (!three_d && a.bulge != 0)
        for (const Vec3& q : bulge_points(local(a), local(b), a.bulge, sampling)) push(world(at, ocs, q, p.tag));
      if (i + 1 < vertices.size()) push(world(at, ocs, local(b), p.tag));
    }
    // A repeated closing vertex is dropped: Polyline::closed never repeats it.
    if (out.points.size() > 2 && out.points.front() == out.points.back()) {
      out.points.pop_back();
      closed = true;
    }
    out.closed = closed && out.points.size() > 2;
    if (out.points.size() >= 2) polylines_.push_back(std::move(out));
  }

  void place_arc(const DxfArc& a, const Placement& at) {
    if (!(a.radius > 0)) fail(a.tag, "radius must be positive");
    const Affine ocs = Affine::ocs_to_wcs(a.extrusion);
    auto points = arc_points(a.centre, a.radius, a.start_deg, a.end_deg, a.full, sampling_at(at));
    std::vector<Vec3> placed;
    placed.reserve(points.size());
    for (const Vec3& q : points) placed.push_back(world(at, ocs, q, a.tag));
    if (a.full) {
      Polyline circle{name_of(a.tag), layer_of(a.tag, at), std::move(placed), true};
      polylines_.push_back(std::move(circle));
    } else {
      pieces_.push_back(Piece{layer_of(a.tag, at), name_of(a.tag), std::move(placed)});
    }
  }

  // A sampled curve lands like an ARC or CIRCLE: closed, a polyline of its
  // own; open, a piece that joins LINE / ARC chains end to end.
  void place_curve(const EntityTag& tag, const std::vector<Vec3>& points, bool closed, const Placement& at) {
    std::vector<Vec3> placed;
    placed.reserve(points.size());
    for (const Vec3& q : points)
      if (Vec3 w = world(at, Affine{}, q, tag); placed.empty() || !(placed.back() == w)) placed.push_back(w);
    if (placed.size() > 2 && placed.front() == placed.back()) {
      placed.pop_back();
      closed = true;
    }
    if (placed.size() < 2) return;
    if (closed && placed.size() > 2)
      polylines_.push_back(Polyline{name_of(tag), layer_of(tag, at), std::move(placed), true});
    else
      pieces_.push_back(Piece{layer_of(tag, at), name_of(tag), std::move(placed)});
  }

  void place_ellipse(const DxfEllipse& e, const Placement& at) {
    EllipseGeometry g{e.centre, e.major, e.ratio, e.start, e.end, false, e.extrusion};
    // DXF writes a whole ellipse as parameters 0 to 2 pi.
    const double turn = 2 * std::acos(-1.0);
    g.full = std::abs(std::remainder(e.end - e.start, turn)) < 1e-9;
    const std::string problem = ellipse_problem(g);
    if (!problem.empty()) fail(e.tag, problem);
    place_curve(e.tag, ellipse_points(g, sampling_at(at)), g.full, at);
  }

  void place_spline(const DxfSpline& s, const Placement& at) {
    NurbsCurve c{s.degree, s.knots, s.control, s.weights};
    if (c.control.empty() && !s.fit.empty()) {
      const std::string problem = fit_problem(s.fit, s.degree);
      if (!problem.empty()) fail(s.tag, problem);
      c = interpolate_fit_points(s.fit, s.degree, s.start_tangent, s.end_tangent);
      warnings_.push_back(label_ + ": " + s.tag.describe() + ": no control points; interpolated through its " +
                          std::to_string(s.fit.size()) +
                          " fit points (between them it may differ slightly from the CAD program's curve)");
    }
    // A closed or periodic spline may list its control points once, with
    // knots for the curve wrapped around: repeat the first p points.
    const std::size_t p = static_cast<std::size_t>(std::max(0, c.degree));
    if ((s.flags & 3) && c.degree >= 1 && c.degree <= kMaxSplineDegree && c.control.size() >= p &&
        c.knots.size() == c.control.size() + 2 * p + 1) {
      for (std::size_t i = 0; i < p; ++i) {
        c.control.push_back(c.control[i]);
        if (!c.weights.empty()) c.weights.push_back(c.weights[i]);
      }
    }
    const std::string problem = nurbs_problem(c);
    if (!problem.empty()) fail(s.tag, problem);
    std::vector<Vec3> points;
    try {
      points = nurbs_points(c, sampling_at(at), options_.max_points - std::min(points_, options_.max_points));
    } catch (const Error& e) {
      fail(s.tag, e.what());
    }
    place_curve(s.tag, points, (s.flags & 1) != 0, at);
  }

  LayerMesh& mesh(const std::string& layer) {
    auto [it, inserted] = meshes_.try_emplace(layer);
    if (inserted) mesh_order_.push_back(layer);
    return it->second;
  }

  // Adds a triangle of world points; a mirroring placement swaps the winding
  // so the normal keeps pointing to the same side of the surface.
  void add_triangle(LayerMesh& m, Vec3 a, Vec3 b, Vec3 c, const Placement& at) {
    if (at.to_world.determinant() < 0) std::swap(b, c);
    Triangle t{m.welder.add(a), m.welder.add(b), m.welder.add(c)};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++degenerate_faces_;
      return;
    }
    m.surface.triangles.push_back(t);
  }

  void place_face(const DxfFace& f, const Placement& at) {
    LayerMesh& m = mesh(layer_of(f.tag, at));
    Vec3 c[4];
    for (int k = 0; k < 4; ++k) c[k] = world(at, Affine{}, f.corners[k], f.tag);
    add_triangle(m, c[0], c[1], c[2], at);
    if (!(c[3] == c[2])) add_triangle(m, c[0], c[2], c[3], at);
  }

  // POLYLINE flag 64: vertex records (flag 64 | 128, or plain) then face
  // records (flag 128 without 64) holding 1-based indices in 71..74
  // (negative: invisible edge).
  void place_polyface(const DxfPolyline& p, const Placement& at) {
    std::vector<Vec3> nodes;
    std::vector<std::array<int, 4>> faces;
    for (const DxfVertex& v : p.vertices) {
      if ((v.flags & 128) && !(v.flags & 64)) faces.push_back(v.face);
      else nodes.push_back(world(at, Affine{}, v.point, p.tag));
    }
    LayerMesh& m = mesh(layer_of(p.tag, at));
    for (std::size_t f = 0; f < faces.size(); ++f) {
      int corners[4];
      int count = 0;
      for (int k = 0; k < 4; ++k) {
        const int index = std::abs(faces[f][k]);
        if (index == 0) continue;
        if (index > static_cast<int>(nodes.size()))
          fail(p.tag, "polyface face " + std::to_string(f + 1) + " index " + std::to_string(index) +
                          " out of range (" + std::to_string(nodes.size()) + " vertices)");
        corners[count++] = index - 1;
      }
      if (count < 3) {
        ++degenerate_faces_;
        continue;
      }
      add_triangle(m, nodes[corners[0]], nodes[corners[1]], nodes[corners[2]], at);
      if (count == 4) add_triangle(m, nodes[corners[0]], nodes[corners[2]], nodes[corners[3]], at);
    }
  }

  // POLYLINE flag 16: an M x N grid of vertices, closed in M (flag 1) and / or N (flag 32).
  void place_polygon_mesh(const DxfPolyline& p, const Placement& at) {
    const std::size_t M = p.m, N = p.n;
    if (M < 2 || N < 2 || p.vertices.size() < M * N)
      fail(p.tag, "polygon mesh of " + std::to_string(M) + " x " + std::to_string(N) + " needs " +
                      std::to_string(M * N) + " vertices, has " + std::to_string(p.vertices.size()));
    std::vector<Vec3> nodes;
    for (std::size_t i = 0; i < M * N; ++i) nodes.push_back(world(at, Affine{}, p.vertices[i].point, p.tag));
    LayerMesh& m = mesh(layer_of(p.tag, at));
    const std::size_t rows = (p.flags & 1) ? M : M - 1, cols = (p.flags & 32) ? N : N - 1;
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < cols; ++j) {
        const Vec3& a = nodes[i * N + j];
        const Vec3& b = nodes[((i + 1) % M) * N + j];
        const Vec3& c = nodes[((i + 1) % M) * N + (j + 1) % N];
        const Vec3& d = nodes[i * N + (j + 1) % N];
        add_triangle(m, a, b, c, at);
        add_triangle(m, a, c, d, at);
      }
  }

  void place_insert(const DxfInsert& i, const Placement& at, int depth) {
    auto found = drawing_.blocks.find(i.block);
    if (found == drawing_.blocks.end()) {
      warnings_.push_back(label_ + ": " + i.tag.describe() + ": no block '" + i.block + "'; skipped");
      return;
    }
    if (std::find(stack_.begin(), stack_.end(), i.block) != stack_.end() || depth >= options_.max_depth) {
      warnings_.push_back(label_ + ": " + i.tag.describe() + ": block '" + i.block +
                          "' inserts itself (or nests too deep); skipped");
      return;
    }
    if (i.scale.x == 0 || i.scale.y == 0 || i.scale.z == 0) {
      warnings_.push_back(label_ + ": " + i.tag.describe() + ": zero scale; skipped");
      return;
    }
    const DxfBlock& block = found->second;
    const int columns = std::max(1, i.columns), rows = std::max(1, i.rows);
    const Affine ocs = Affine::ocs_to_wcs(i.extrusion);
    stack_.push_back(i.block);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        if (++instances_ > options_.max_instances)
          throw Error(label_ + ": " + i.tag.describe() + ": more than " + std::to_string(options_.max_instances) +
                      " block instances (nested arrays); refused");
        // block point -> base-relative -> scaled -> array cell -> rotated -> inserted -> OCS -> outer
        Affine local = Affine::translation(-1.0 * block.base)
                           .then(Affine::scaling(i.scale))
                           .then(Affine::translation({c * i.column_spacing, r * i.row_spacing, 0}))
                           .then(Affine::rotation_z(i.angle_deg))
                           .then(Affine::translation(i.insertion))
                           .then(ocs);
        Placement inner{local.then(at.to_world), layer_of(i.tag, at), 0};
        inner.stretch = inner.to_world.max_stretch();
        place(block.entities, inner, depth + 1);
      }
    stack_.pop_back();
  }

  const std::string& label_;
  const DxfDrawing& drawing_;
  const FlattenOptions& options_;
  Progress& progress_;
  std::vector<Polyline> polylines_;
  std::vector<Piece> pieces_;
  std::map<std::string, LayerMesh> meshes_;
  std::vector<std::string> mesh_order_;
  std::vector<std::string> stack_, warnings_;
  std::size_t points_ = 0, instances_ = 0, degenerate_faces_ = 0;
};

}  // namespace

ImportedData flatten(const std::string& label, const DxfDrawing& drawing, const FlattenOptions& options,
                     Progress& progress) {
  return Flattener(label, drawing, options, progress).run();
}

}  // namespace adit::dxf
