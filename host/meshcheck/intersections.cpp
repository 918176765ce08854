// Triangle-triangle intersections within and between surfaces. Candidate
// pairs come from CGAL's box intersection (overlapping bounding boxes, never
// all pairs); each candidate is decided with exact predicates. Triangles of
// one surface that share nodes are neighbours, not intersections, unless
// they fold onto each other (shared edge) or an opposite edge pierces the
// other triangle (shared node) -- the rule of CGAL's self_intersections().
#include "mesh_check_parts.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace adit::core::meshcheck {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

struct Entry {
  MeshTriangleRef ref;
  std::array<std::uint32_t, 3> nodes;
  std::array<Point, 3> corners;
};

bool shared_edge_folds(const Entry& a, const Entry& b) {
  // shared nodes p, q; the others r (in a) and s (in b)
  int ia = -1, ib = -1;  // index of the unshared corner
  for (int i = 0; i < 3; ++i) {
    if (std::find(b.nodes.begin(), b.nodes.end(), a.nodes[i]) == b.nodes.end()) ia = i;
    if (std::find(a.nodes.begin(), a.nodes.end(), b.nodes[i]) == a.nodes.end()) ib = i;
  }
  const Point& p = a.corners[(ia + 1) % 3];
  const Point& q = a.corners[(ia + 2) % 3];
  const Point& r = a.corners[ia];
  const Point& s = b.corners[ib];
  return CGAL::orientation(p, q, r, s) == CGAL::COPLANAR &&
         CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
}

// True when both points lie strictly on one side of the triangle's plane:
// then the segment between them cannot meet the triangle (exact predicate).
bool strictly_one_side(const Entry& t, const Point& p, const Point& q) {
  const auto op = CGAL::orientation(t.corners[0], t.corners[1], t.corners[2], p);
  return op != CGAL::COPLANAR && op == CGAL::orientation(t.corners[0], t.corners[1], t.corners[2], q);
}

bool shared_node_pierces(const Entry& a, const Entry& b) {
  int ia = 0, ib = 0;  // index of the shared corner in each
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.nodes[i] == b.nodes[j]) ia = i, ib = j;
  // the usual case for neighbours on a smooth surface, decided by four
  // orientation tests instead of two segment-triangle intersections
  if (strictly_one_side(b, a.corners[(ia + 1) % 3], a.corners[(ia + 2) % 3]) &&
      strictly_one_side(a, b.corners[(ib + 1) % 3], b.corners[(ib + 2) % 3]))
    return false;
  Kernel::Segment_3 opposite_a(a.corners[(ia + 1) % 3], a.corners[(ia + 2) % 3]);
  Kernel::Segment_3 opposite_b(b.corners[(ib + 1) % 3], b.corners[(ib + 2) % 3]);
  Kernel::Triangle_3 ta(a.corners[0], a.corners[1], a.corners[2]);
  Kernel::Triangle_3 tb(b.corners[0], b.corners[1], b.corners[2]);
  return CGAL::do_intersect(opposite_a, tb) || CGAL::do_intersect(opposite_b, ta);
}

bool intersect(const Entry& a, const Entry& b) {
  if (a.ref.surface == b.ref.surface) {
    int shared = 0;
    for (std::uint32_t n : a.nodes) shared += std::count(b.nodes.begin(), b.nodes.end(), n);
    if (shared >= 3) return true;  // the same triangle twice
    if (shared == 2) return shared_edge_folds(a, b);
    if (shared == 1) return shared_node_pierces(a, b);
  }
  return CGAL::do_intersect(Kernel::Triangle_3(a.corners[0], a.corners[1], a.corners[2]),
                            Kernel::Triangle_3(b.corners[0], b.corners[1], b.corners[2]));
}

bool before(const MeshTriangleRef& x, const MeshTriangleRef& y) {
  return x.surface != y.surface ? x.surface < y.surface : x.triangle < y.triangle;
}

}  // namespace

void check_intersections(const std::vector<TriangleSurface>& surfaces, const Usable& usable,
                         const MeshCheckOptions& options, MeshCheckReport& report, Progress& progress) {
  progress.report(0.0, "intersections: candidate pairs");
  std::vector<Entry> entries;
  for (std::uint32_t si = 0; si < surfaces.size(); ++si) {
    const TriangleSurface& s = surfaces[si];
    for (std::uint32_t ti = 0; ti < s.triangles.size(); ++ti) {
      if (!usable[si][ti]) continue;
      Entry e{{si, ti}, s.triangles[ti], {}};
      for (int k = 0; k < 3; ++k) {
        const Vec3& v = s.vertices[e.nodes[k]];
        e.corners[k] = Point(v.x, v.y, v.z);
      }
      // the quality check's threshold is relative; exact collinearity is
      // a precondition of CGAL's triangle tests
      if (CGAL::collinear(e.corners[0], e.corners[1], e.corners[2])) continue;
      entries.push_back(e);
    }
  }
  std::vector<Box> boxes;
  boxes.reserve(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& c = entries[i].corners;
    boxes.emplace_back(c[0].bbox() + c[1].bbox() + c[2].bbox(), i);
  }
  // Candidate pairs first (overlapping boxes), then the exact tests split
  // over two threads (this is a 2-core target); the sort below makes the
  // result independent of the split.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates;
  constexpr std::size_t kCheckEvery = 4096;
  CGAL::box_self_intersection_d<CGAL::Sequential_tag>(
      boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
        candidates.emplace_back(static_cast<std::uint32_t>(x.info()), static_cast<std::uint32_t>(y.info()));
        if (candidates.size() % kCheckEvery == 0) progress.check();
      });
  progress.check();
  progress.report(0.0, "intersections: " + std::to_string(candidates.size()) + " candidate pairs");
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<std::vector<IntersectingPair>> per_thread(threads);
  // Threads stop at the flag; only the calling thread reports, and the
  // exception is thrown there once both have stopped.
  std::atomic<bool> stop{false};
  auto work = [&](unsigned part) {
    const std::size_t begin = candidates.size() * part / threads, end = candidates.size() * (part + 1) / threads;
    for (std::size_t k = begin; k < end; ++k) {
      if ((k - begin) % kCheckEvery == 0) {
        if (progress.cancelled()) stop = true;
        if (stop) return;
        if (part == 0) progress.report(double(k - begin) / double(end - begin), "intersections");
      }
      const Entry& a = entries[candidates[k].first];
      const Entry& b = entries[candidates[k].second];
      if (!intersect(a, b)) continue;
      per_thread[part].push_back(before(a.ref, b.ref) ? IntersectingPair{a.ref, b.ref}
                                                      : IntersectingPair{b.ref, a.ref});
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  if (stop) throw Cancelled();
  std::vector<IntersectingPair> found;
  for (auto& part : per_thread) found.insert(found.end(), part.begin(), part.end());
  // Box intersection reports in an order of its own: sort for determinism.
  std::sort(found.begin(), found.end(), [](const IntersectingPair& x, const IntersectingPair& y) {
    if (before(x.first, y.first) || before(y.first, x.first)) return before(x.first, y.first);
    return before(x.second, y.second);
  });
  report.intersecting_pair_count = found.size();
  if (found.size() > options.list_limit) found.resize(options.list_limit);
  report.intersecting_pairs = std::move(found);
  report.intersections_checked = true;
}

}  // namespace adit::core::meshcheck
