#include "quadtree_facer.h"

#include "face_geometry.h"
#include "face_triangulation.h"
#include "node_insertion.h"

#include <adit/error.h>
#include <adit/meshing/polyline_tools.h>
#include <adit/parameter_reading.h>

#include <algorithm>
#include <cmath>

namespace adit::facer {


namespace {

// Triangles worse than this get a node at their circumcentre (the
// contract's limit is 3; refining from 2.5 leaves a margin).
constexpr double kRefineAbove = 2.5;

const char* const kDirections[] = {"right-hand", "left-hand", "+x", "-x", "+y", "-y", "+z", "-z"};

// The rock side of region 1 (inside side 0 only), as a unit vector.
Vec3 rock_direction(const std::string& choice, Vec3 normal) {
  if (choice == "right-hand") return normal;
  if (choice == "left-hand") return -1.0 * normal;
  Vec3 axis;
  if (choice == "+x") axis = {1, 0, 0};
  else if (choice == "-x") axis = {-1, 0, 0};
  else if (choice == "+y") axis = {0, 1, 0};
  else if (choice == "-y") axis = {0, -1, 0};
  else if (choice == "+z") axis = {0, 0, 1};
  else if (choice == "-z") axis = {0, 0, -1};
  else throw Error("facer: rock_direction '" + choice + "' is not one of right-hand, left-hand, +x ... -z");
  const double d = dot(axis, normal);
  if (std::abs(d) < 1e-3) throw Error("facer: rock_direction " + choice + " lies in the face's plane");
  return d > 0 ? normal : -1.0 * normal;
}

// Aspect ratio sqrt(3) L^2 / (4 A) of a plane triangle (1 equilateral).
double aspect(Point2 a, Point2 b, Point2 c) {
  const double l2 = std::max({(b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y),
                              (c.x - b.x) * (c.x - b.x) + (c.y - b.y) * (c.y - b.y),
                              (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y)});
  const double area = orient(a, b, c) / 2;
  return area > 0 ? std::sqrt(3.0) * l2 / (4 * area) : INFINITY;
}

// Where the nodes left a poorly shaped triangle (next to a finely divided
// boundary, say), its circumcentre is added and the face triangulated
// again (Delaunay refinement), a few rounds at most.
FaceMesh refine(FaceMesh face, const std::vector<Loop2>& loops, const std::vector<Point2>& boundary, double limit) {
  constexpr int kRounds = 4;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<Point2> interior, added;
    for (std::size_t v = boundary.size(); v < face.nodes.size(); ++v) {
      if (!face.on_boundary[v]) interior.push_back(face.nodes[v]);
    }
    for (const auto& t : face.triangles) {
      const Point2 a = face.nodes[t[0]], b = face.nodes[t[1]], c = face.nodes[t[2]];
      if (aspect(a, b, c) <= limit) continue;
      const double d = 2 * orient(a, b, c);
      const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y, c2 = c.x * c.x + c.y * c.y;
      const Point2 centre{(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
                          (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d};
      const double r = std::hypot(centre.x - a.x, centre.y - a.y);
      if (region_code(loops, centre) == 0 || distance_to_boundary(loops, centre) < 0.5 * r) continue;
      bool crowded = false;
      for (const Point2& q : added) crowded = crowded || std::hypot(q.x - centre.x, q.y - centre.y) < r;
      if (!crowded) added.push_back(centre);
    }
    if (added.empty()) break;
    interior.insert(interior.end(), added.begin(), added.end());
    face = triangulate_face(loops, boundary, interior);
  }
  return face;
}

}  // namespace

std::string QuadtreeFacer::description() const {
  return "Meshes a planar face bounded by closed polylines: an end face (one boundary) or an "
         "intersection face (thesis Fig. 3.11). Side convention: polylines on the same layer as "
         "the first polyline are side A, those on any other layer side B ('sides' = single puts "
         "all on side A). The face is the region inside side A's polylines or inside side B's, "
         "but not both (odd-parity rule, so a polyline inside another of its side is a hole). "
         "'rock_direction' gives the normal (into the rock) over the side-A-only region: the "
         "right-hand normal of the first polyline, its reverse, or the plane normal nearest a "
         "world axis; the side-B-only region faces the opposite way. Every boundary segment is "
         "kept as an edge and gets no new nodes (unless 'refine_boundary'), except where "
         "boundaries cross between vertices; boundary nodes keep their exact coordinates. Nodes of a boundary that lie on "
         "a straight line between their neighbours (to rounding) may be left out of the "
         "triangles; the assembly (adit mesh) splits the adjoining triangle there.";
}

std::vector<ParamDesc> QuadtreeFacer::parameters() const {
  return {real_param("element_size", 0.0, "m",
                     "Target edge length inside the face; 0 uses the mean boundary segment length.", 0.0, 1e6),
          choice_param("insertion", "quadtree", {"quadtree", "grid"},
                       "Interior node insertion: balanced quadtree or jittered grid."),
          choice_param("rock_direction", "right-hand",
                       std::vector<std::string>(std::begin(kDirections), std::end(kDirections)),
                       "Normal of the side-A region, pointing into the rock."),
          choice_param("sides", "by-layer", {"by-layer", "single"},
                       "How boundaries are assigned to sides: by layer, or all on one side."),
          real_param("min_distance", 0.75, "", "Grid insertion: minimum node spacing as a fraction of element_size.",
                     0.1, 2.0),
          integer_param("smoothing_iterations", 5, 0, 100, "Laplacian smoothing passes."),
          boolean_param("refine_boundary", false,
                        "Split boundary segments longer than element_size (breaks conformity with given edges)."),
          integer_param("seed", 1, 0, 4294967295.0, "Seed of the jittered grid.")};
}

TriangleSurface QuadtreeFacer::mesh(const std::vector<Polyline>& inputs, const ParamValues& given,
                                    Progress& progress) const {
  const ParameterReader params(*this, given);
  if (inputs.empty()) throw Error("facer: needs at least one closed boundary polyline");
  const bool single_side = params.choice("sides") == "single";
  const std::string insertion = params.choice("insertion");

  // Boundaries in 3D, cleaned; their exact points become the output nodes.
  std::vector<std::vector<Vec3>> rings;
  std::vector<Vec3> all;
  for (const Polyline& line : inputs) {
    const std::string what = "face boundary '" + line.name + "'";
    if (!line.closed) throw Error(what + ": must be a closed polyline");
    std::vector<Vec3> pts = meshing::cleaned_points(line, 0, what);
    all.insert(all.end(), pts.begin(), pts.end());
    rings.push_back(std::move(pts));
  }
  const double size = meshing::extent(all);
  if (!(size > 0) || !std::isfinite(size)) throw Error("facer: the boundaries have no extent");
  for (std::size_t k = 0; k < rings.size(); ++k) {
    rings[k] = meshing::cleaned_points({inputs[k].name, inputs[k].layer, rings[k], true}, 1e-9 * size,
                                       "face boundary '" + inputs[k].name + "'");
    if (rings[k].size() < 3) throw Error("face boundary '" + inputs[k].name + "': needs at least 3 distinct points");
  }
  const Vec3 newell = meshing::newell_normal(rings[0]);
  if (!(norm(newell) > 1e-9 * size * size)) throw Error("face boundary '" + inputs[0].name + "': encloses no area");
  const Vec3 normal = meshing::unit(newell, "face normal");

  double h = params.real("element_size");
  if (!(h > 0)) {
    double total = 0;
    std::size_t segments = 0;
    for (const auto& r : rings) {
      total += meshing::chain_length(r, true);
      segments += r.size();
    }
    h = total / segments;
  }
  if (!std::isfinite(h) || !(h > 1e-9 * size)) throw Error("facer: element_size is too small for the face");
  if (params.boolean("refine_boundary")) {
    for (auto& r : rings) r = meshing::subdivide(r, true, h);
  }
  // Refuse absurd node counts before allocating them.
  double area_bound = 0;
  for (const auto& r : rings) area_bound += norm(meshing::newell_normal(r)) / 2;
  if (area_bound / (h * h) > 2e6) throw Error("facer: element_size is too small (millions of nodes)");

  const FacePlane plane = make_plane(rings[0][0], normal);
  std::vector<Loop2> loops;
  std::vector<Vec3> boundary_nodes;
  std::vector<Point2> nodes2;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    Loop2 loop;
    loop.side = single_side || inputs[k].layer == inputs[0].layer ? 0 : 1;
    for (const Vec3& p : rings[k]) {
      if (std::abs(dot(p - plane.origin, normal)) > std::max(0.1 * h, 1e-6 * size)) {
        throw Error("face boundary '" + inputs[k].name + "': is not in the plane of '" + inputs[0].name + "'");
      }
      loop.node_ids.push_back(static_cast<std::uint32_t>(boundary_nodes.size()));
      loop.points.push_back(plane.to_plane(p));
      nodes2.push_back(loop.points.back());
      boundary_nodes.push_back(p);
    }
    loops.push_back(std::move(loop));
  }
  progress.check();
  progress.report(0.1, "inserting nodes");
  const std::vector<Point2> interior =
      insertion == "quadtree"
          ? quadtree_nodes(loops, h)
          : grid_nodes(loops, h, params.real("min_distance"), static_cast<std::uint32_t>(params.integer("seed")));
  progress.check();
  progress.report(0.4, "triangulating");
  FaceMesh face = triangulate_face(loops, nodes2, interior);
  if (face.triangles.empty()) throw Error("facer: the face region is empty (the sides' polygons coincide)");
  progress.report(0.7, "smoothing");
  const int passes = static_cast<int>(params.integer("smoothing_iterations"));
  if (passes > 0) {
    smooth(face, passes);
    // Smoothing moved nodes off the Delaunay configuration; restore it.
    face = retriangulate(loops, face);
  }
  face = refine(std::move(face), loops, nodes2, kRefineAbove);

  // Output: only used nodes; boundary nodes with their exact coordinates.
  const Vec3 rock_a = rock_direction(params.choice("rock_direction"), normal);
  const bool keep_a = dot(rock_a, normal) > 0;  // CCW in the plane faces +normal
  TriangleSurface surface;
  surface.name = inputs[0].name;
  surface.layer = inputs[0].layer;
  std::vector<std::uint32_t> remap(face.nodes.size(), UINT32_MAX);
  auto node = [&](std::uint32_t v) {
    if (remap[v] == UINT32_MAX) {
      remap[v] = static_cast<std::uint32_t>(surface.vertices.size());
      surface.vertices.push_back(v < boundary_nodes.size() ? boundary_nodes[v] : plane.to_space(face.nodes[v]));
    }
    return remap[v];
  };
  for (std::size_t t = 0; t < face.triangles.size(); ++t) {
    const auto& tri = face.triangles[t];
    const bool keep = (face.region[t] == 1) == keep_a;
    const std::uint32_t a = node(tri[0]), b = node(tri[1]), c = node(tri[2]);
    surface.triangles.push_back(keep ? Triangle{a, b, c} : Triangle{a, c, b});
  }
  progress.report(1.0, "faced");
  return surface;
}

}  // namespace adit::facer
