#include "exact_section.h"

#include "wall_section.h"

#include <adit/error.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>

namespace adit::cutting_plane {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr std::uint32_t kNoIndex = 0xffffffffu;
struct VertexInfo {
  double value = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t index = kNoIndex;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K,
                                                       CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: constraints may cross (two openings' sections that
// touch, a wall cut running along the box's edge).
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using P2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// Inside an opening or not, by CGAL's ray-parity test on the walls.
class OpeningTest {
 public:
  explicit OpeningTest(const std::vector<TriangleSurface>& walls) {
    for (const TriangleSurface& wall : walls) {
      std::vector<Mesh::Vertex_index> ids;
      ids.reserve(wall.vertices.size());
      for (const Vec3& p : wall.vertices) ids.push_back(mesh_.add_vertex({p.x, p.y, p.z}));
      for (const Triangle& t : wall.triangles)
        if (mesh_.add_face(ids[t[0]], ids[t[1]], ids[t[2]]) == Mesh::null_face())
          throw Error("wall '" + wall.name +
                      "': a triangle joins the surface non-manifoldly, so the plane cannot "
                      "be cut exactly by it (evaluation=grid does not need the walls)");
      if (!wall.triangles.empty() && !CGAL::is_closed(mesh_))
        throw Error("wall '" + wall.name +
                    "' is not a closed surface, so its inside is not defined and the plane "
                    "cannot be cut exactly by it (evaluation=grid does not need the walls)");
    }
    if (!mesh_.is_empty()) side_.emplace(mesh_);
  }
  bool inside(const Vec3& p) const {
    return side_ && (*side_)(K::Point_3(p.x, p.y, p.z)) == CGAL::ON_BOUNDED_SIDE;
  }

 private:
  Mesh mesh_;
  std::optional<CGAL::Side_of_triangle_mesh<Mesh, K>> side_;
};

P2 centroid(CDT::Face_handle f) {
  return CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
}

// Every finite face is rock but those reachable from a seed (a point inside
// an opening) without crossing a constraint, as the mesher marks them.
void mark_domain(CDT& cdt, const std::vector<P2>& seeds) {
  for (CDT::Face_handle f : cdt.finite_face_handles()) f->set_in_domain(true);
  std::vector<CDT::Face_handle> stack;
  for (const P2& seed : seeds) {
    const CDT::Face_handle start = cdt.locate(seed);
    if (cdt.is_infinite(start) || !start->is_in_domain()) continue;
    start->set_in_domain(false);
    stack.push_back(start);
    while (!stack.empty()) {
      const CDT::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const CDT::Face_handle n = f->neighbor(i);
        if (cdt.is_infinite(n) || !n->is_in_domain() || f->is_constrained(i)) continue;
        n->set_in_domain(false);
        stack.push_back(n);
      }
    }
  }
}

using EdgeKey = std::pair<const void*, const void*>;
EdgeKey edge_key(CDT::Vertex_handle a, CDT::Vertex_handle b) {
  const void* pa = &*a;
  const void* pb = &*b;
  return pa < pb ? EdgeKey{pa, pb} : EdgeKey{pb, pa};
}

}  // namespace

ExactSectionStats cut_exact(const std::vector<TriangleSurface>& walls, const Plane& plane, Vec3 lo,
                            Vec3 hi, const PointValues& values, const ExactSectionOptions& options,
                            Section& out) {
  out.positions.clear();
  out.values.clear();
  out.triangles.clear();
  ExactSectionStats stats;
  if (!(options.max_edge > 0)) throw Error("cutting plane: the triangle size must be positive");
  const PlaneFrame frame = plane_frame(plane);
  const std::vector<Point2> polygon = box_section(frame, lo, hi);
  if (polygon.empty()) return stats;
  const OpeningTest openings(walls);
  const std::vector<Segment2> segments = wall_section(frame, walls, polygon);
  stats.wall_segments = segments.size();

  CDT cdt;
  for (std::size_t n = 0; n < polygon.size(); ++n) {
    const Point2& a = polygon[n];
    const Point2& b = polygon[(n + 1) % polygon.size()];
    cdt.insert_constraint(P2(a[0], a[1]), P2(b[0], b[1]));
  }
  for (const Segment2& s : segments) cdt.insert_constraint(P2(s.a[0], s.a[1]), P2(s.b[0], s.b[1]));
  auto at = [&](const P2& p) { return frame.point(p.x(), p.y()); };

  // Seeds: a point in each region of the plane that lies in an opening.
  std::vector<P2> seeds;
  for (CDT::Face_handle f : cdt.finite_face_handles())
    if (openings.inside(at(centroid(f)))) seeds.push_back(centroid(f));
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, options.max_edge),
                               false);
  mark_domain(cdt, seeds);

  // Values at every rock vertex still without one.
  auto evaluate_missing = [&] {
    std::vector<CDT::Vertex_handle> missing;
    std::set<const void*> listed;
    for (CDT::Face_handle f : cdt.finite_face_handles()) {
      if (!f->is_in_domain()) continue;
      for (int i = 0; i < 3; ++i) {
        const CDT::Vertex_handle v = f->vertex(i);
        if (std::isnan(v->info().value) && listed.insert(&*v).second) missing.push_back(v);
      }
    }
    if (missing.empty()) return;
    std::vector<Vec3> points;
    points.reserve(missing.size());
    for (const CDT::Vertex_handle v : missing) points.push_back(at(v->point()));
    const std::vector<double> got = values(points);
    if (got.size() != points.size())
      throw Error("cutting plane: values for " + std::to_string(got.size()) + " of " +
                  std::to_string(points.size()) + " points");
    for (std::size_t n = 0; n < missing.size(); ++n) missing[n]->info().value = got[n];
    stats.evaluated += points.size();
  };
  evaluate_missing();

  double vmin = INFINITY, vmax = -INFINITY;
  for (CDT::Vertex_handle v : cdt.finite_vertex_handles())
    if (std::isfinite(v->info().value)) {
      vmin = std::min(vmin, v->info().value);
      vmax = std::max(vmax, v->info().value);
    }
  const double tolerance = options.tolerance * (vmax > vmin ? vmax - vmin : 1.0);

  // Within near_wall of a wall segment (2D), where refinement is tried.
  const double near2 = options.near_wall * options.near_wall;
  auto near_wall = [&](const P2& p) {
    for (const Segment2& s : segments) {
      const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
      const double length2 = dx * dx + dy * dy;
      double t = length2 > 0 ? ((p.x() - s.a[0]) * dx + (p.y() - s.a[1]) * dy) / length2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = s.a[0] + t * dx - p.x(), ey = s.a[1] + t * dy - p.y();
      if (ex * ex + ey * ey <= near2) return true;
    }
    return false;
  };

  // Refinement: split every rock edge near a wall whose midpoint value
  // differs from the linear interpolation by more than the tolerance, until
  // none does.
  std::set<EdgeKey> linear;  // edges whose midpoint was tested and found linear enough
  const double min_length2 = 4 * options.min_edge * options.min_edge;
  for (int round = 0; round < options.max_rounds; ++round) {
    struct Candidate {
      CDT::Vertex_handle a, b;
      P2 mid;
    };
    std::vector<Candidate> candidates;
    std::set<EdgeKey> listed;
    for (CDT::Face_handle f : cdt.finite_face_handles()) {
      if (!f->is_in_domain()) continue;
      for (int i = 0; i < 3; ++i) {
        const CDT::Vertex_handle a = f->vertex(CDT::cw(i)), b = f->vertex(CDT::ccw(i));
        const EdgeKey key = edge_key(a, b);
        if (linear.count(key) || CGAL::squared_distance(a->point(), b->point()) < min_length2 ||
            !listed.insert(key).second)
          continue;
        if (!near_wall(a->point()) && !near_wall(b->point())) {
          linear.insert(key);
          continue;
        }
        candidates.push_back({a, b, CGAL::midpoint(a->point(), b->point())});
      }
    }
    if (candidates.empty()) break;
    std::vector<Vec3> points;
    points.reserve(candidates.size());
    for (const Candidate& c : candidates) points.push_back(at(c.mid));
    const std::vector<double> got = values(points);
    if (got.size() != points.size())
      throw Error("cutting plane: values for " + std::to_string(got.size()) + " of " +
                  std::to_string(points.size()) + " points");
    stats.evaluated += points.size();
    std::vector<std::pair<P2, double>> split;
    stats.largest_change = 0;
    for (std::size_t n = 0; n < candidates.size(); ++n) {
      const Candidate& c = candidates[n];
      const double linear_value = 0.5 * (c.a->info().value + c.b->info().value);
      const double change = std::abs(got[n] - linear_value);
      if (!std::isfinite(change)) {
        linear.insert(edge_key(c.a, c.b));  // no value at the midpoint or an end: nothing to gain
        continue;
      }
      stats.largest_change = std::max(stats.largest_change, change);
      if (change > tolerance)
        split.emplace_back(c.mid, got[n]);
      else
        linear.insert(edge_key(c.a, c.b));
    }
    if (split.empty()) break;
    const std::size_t room = options.max_points > cdt.number_of_vertices()
                                 ? options.max_points - cdt.number_of_vertices()
                                 : 0;
    if (split.size() > room) split.resize(room);
    if (split.empty()) break;
    for (const auto& [p, value] : split) cdt.insert(p)->info().value = value;
    stats.refined += split.size();
    stats.rounds = round + 1;
    mark_domain(cdt, seeds);
    evaluate_missing();  // a split constraint's new vertex on the other side
  }

  for (CDT::Face_handle f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    for (int i = 0; i < 3; ++i) {
      VertexInfo& info = f->vertex(i)->info();
      if (info.index == kNoIndex) {
        info.index = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(at(f->vertex(i)->point()));
        out.values.push_back(info.value);
      }
      out.triangles.push_back(info.index);
    }
  }
  return stats;
}

}  // namespace adit::cutting_plane
