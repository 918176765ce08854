#include "mesh_invariants.h"
#include "node_insertion.h"
#include "quadtree_facer.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace adit;
using adit::facer::QuadtreeFacer;

namespace {

// Rectangle in the z = z0 plane, counter-clockwise seen from +z, its edges
// split into segments of about `step`.
Polyline rectangle(const std::string& layer, double x0, double y0, double x1, double y1, double step,
                   double z0 = 0) {
  Polyline p{"rect-" + layer, layer, {}, true};
  const Vec3 corners[4] = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}};
  for (int c = 0; c < 4; ++c) {
    const Vec3 a = corners[c], b = corners[(c + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / step - 1e-9)));
    for (int k = 0; k < n; ++k) p.points.push_back(a + (static_cast<double>(k) / n) * (b - a));
  }
  return p;
}

ParamValues params(const std::string& insertion, const std::string& rock = "right-hand") {
  ParamValues p;
  p.set("insertion", insertion);
  p.set("rock_direction", rock);
  return p;
}

using EdgeSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

// Boundary edges of the face, as pairs of rounded coordinates' indices.
std::set<std::pair<std::string, std::string>> open_edges_by_position(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  }
  auto key = [&](std::uint32_t i) {
    const Vec3 v = s.vertices[i];
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", v.x, v.y, v.z);
    return std::string(buf);
  };
  std::set<std::pair<std::string, std::string>> out;
  for (const auto& [e, n] : uses) {
    if (n == 1) out.insert(std::minmax(key(e.first), key(e.second)));
  }
  return out;
}

std::set<std::pair<std::string, std::string>> segments(const std::vector<Polyline>& lines) {
  std::set<std::pair<std::string, std::string>> out;
  for (const Polyline& l : lines) {
    TriangleSurface s;
    s.vertices = l.points;
    for (std::uint32_t i = 0; i < l.points.size(); ++i) {
      s.triangles.push_back({i, static_cast<std::uint32_t>((i + 1) % l.points.size()), i});
    }
    for (const auto& t : s.triangles) {
      auto k = [&](std::uint32_t i) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", s.vertices[i].x, s.vertices[i].y, s.vertices[i].z);
        return std::string(buf);
      };
      out.insert(std::minmax(k(t[0]), k(t[1])));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("an end face fills its boundary exactly, keeping every boundary segment", "[facer]") {
  SilentProgress progress;
  for (const std::string insertion : {"quadtree", "grid"}) {
    CAPTURE(insertion);
    const Polyline square = rectangle("end", 0, 0, 10, 6, 1.0);
    const TriangleSurface s = QuadtreeFacer().mesh({square}, params(insertion), progress);
    REQUIRE(test::indices_valid(s));
    CHECK_FALSE(test::has_degenerate_triangle(s));
    CHECK(test::area(s) == Approx(60).epsilon(1e-12));  // flat: exact
    INFO(test::worst_triangle(s));
    CHECK(test::max_aspect_ratio(s) <= 3.0);
    // Open edges are exactly the given segments: nothing inserted on them.
    CHECK(open_edges_by_position(s) == segments({square}));
    CHECK(s.vertices.size() > square.points.size());  // interior nodes were added
    for (const auto& t : s.triangles) CHECK(test::normal_of(s, t).z == Approx(1.0));
  }
}

TEST_CASE("rock_direction turns the face", "[facer]") {
  SilentProgress progress;
  const Polyline square = rectangle("end", 0, 0, 4, 4, 1.0);
  for (const auto& [choice, sign] : std::vector<std::pair<std::string, double>>{
           {"right-hand", 1}, {"left-hand", -1}, {"+z", 1}, {"-z", -1}}) {
    const TriangleSurface s = QuadtreeFacer().mesh({square}, params("quadtree", choice), progress);
    for (const auto& t : s.triangles) CHECK(test::normal_of(s, t).z == Approx(sign));
  }
  CHECK_THROWS_AS(QuadtreeFacer().mesh({square}, params("quadtree", "+x"), progress), Error);  // in the plane
}

TEST_CASE("the balanced quadtree's neighbouring leaves differ by at most one level", "[facer]") {
  // A fine boundary along one edge forces deep boxes next to coarse ones.
  Polyline fine{"fine", "", {}, true};
  for (int k = 0; k <= 64; ++k) fine.points.push_back({k / 64.0 * 16, 0, 0});
  fine.points.push_back({16, 16, 0});
  fine.points.push_back({0, 16, 0});
  adit::facer::Loop2 loop;
  for (const Vec3& p : fine.points) loop.points.push_back({p.x, p.y});
  const auto tree = adit::facer::balanced_quadtree({loop}, 8.0);
  int deepest = 0, coarsest = 99;
  for (const auto& b : tree.leaves) {
    deepest = std::max(deepest, b.level);
    coarsest = std::min(coarsest, b.level);
  }
  CHECK(deepest - coarsest >= 3);  // the test has gradation to check
  // Leaves as squares in units of the deepest level; any two that touch
  // (share an edge or a corner) must be within one level.
  struct Box { long long x0, y0, x1, y1; int level; };
  std::vector<Box> boxes;
  double covered = 0;
  for (const auto& b : tree.leaves) {
    const long long s = 1LL << (deepest - b.level);
    boxes.push_back({b.i * s, b.j * s, (b.i + 1) * s, (b.j + 1) * s, b.level});
    covered += static_cast<double>(s) * s;
  }
  CHECK(covered == Approx(std::pow(4.0, deepest)));  // leaves tile the root
  int violations = 0;
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size(); ++b) {
      const Box &p = boxes[a], &q = boxes[b];
      const bool touch = p.x0 <= q.x1 && q.x0 <= p.x1 && p.y0 <= q.y1 && q.y0 <= p.y1;
      if (touch && std::abs(p.level - q.level) > 1) ++violations;
    }
  }
  CHECK(violations == 0);
}

TEST_CASE("an intersection face meshes where the two sides do not overlap (Fig. 3.11)", "[facer]") {
  SilentProgress progress;
  // Side A: 10 x 8; side B: 8 x 8 shifted by (5, 4); their outlines cross
  // at (10, 4) and (5, 8), which are not vertices of either.
  const Polyline a = rectangle("A", 0, 0, 10, 8, 1.0);
  Polyline b = rectangle("B", 5, 4, 13, 12, 1.0);
  b.points.erase(b.points.begin() + 1);  // irregular spacing is fine
  for (const std::string insertion : {"quadtree", "grid"}) {
    CAPTURE(insertion);
    const TriangleSurface s = QuadtreeFacer().mesh({a, b}, params(insertion, "+z"), progress);
    REQUIRE(test::indices_valid(s));
    CHECK_FALSE(test::has_degenerate_triangle(s));
    // |A| + |B| - 2 |A n B| = 80 + 64 - 2 * 20, exact for flat triangles.
    CHECK(test::area(s) == Approx(104).epsilon(1e-9));
    double up = 0, down = 0;
    for (const auto& t : s.triangles) {
      const Vec3 n = test::normal_of(s, t);
      const Vec3 c = (1.0 / 3) * (s.vertices[t[0]] + s.vertices[t[1]] + s.vertices[t[2]]);
      const double tri = norm(cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]])) / 2;
      const bool in_a = c.x < 10 && c.y < 8;
      CHECK(n.z == Approx(in_a ? 1.0 : -1.0));  // A-only faces +z, B-only -z
      (n.z > 0 ? up : down) += tri;
    }
    CHECK(up == Approx(60).epsilon(1e-9));
    CHECK(down == Approx(44).epsilon(1e-9));
    INFO(test::worst_triangle(s));
    CHECK(test::max_aspect_ratio(s) <= 3.0);
  }
}

TEST_CASE("a wall with holes for the tunnels on its other side", "[facer]") {
  SilentProgress progress;
  const Polyline wall = rectangle("wall", 0, 0, 30, 20, 2.0);
  const Polyline hole1 = rectangle("tunnels", 4, 2, 10, 9, 1.0);
  const Polyline hole2 = rectangle("tunnels", 18, 2, 24, 9, 1.0);
  ParamValues p = params("quadtree");
  p.set("element_size", 2.0);
  const TriangleSurface s = QuadtreeFacer().mesh({wall, hole1, hole2}, p, progress);
  CHECK(test::area(s) == Approx(600 - 2 * 42).epsilon(1e-9));
  CHECK(open_edges_by_position(s) == segments({wall, hole1, hole2}));
  INFO(test::worst_triangle(s));
    CHECK(test::max_aspect_ratio(s) <= 3.0);
  // The holes' side would face the other way, but no part of it lies
  // outside the wall, so every triangle faces +z.
  for (const auto& t : s.triangles) CHECK(test::normal_of(s, t).z == Approx(1.0));
}

TEST_CASE("faces are deterministic and independent of a large offset", "[facer]") {
  SilentProgress progress;
  const Vec3 d{2e6, -1e6, 500};
  const Polyline a = rectangle("A", 0, 0, 10, 8, 1.0);
  const Polyline b = rectangle("B", 5, 4, 13, 12, 1.0);
  for (const std::string insertion : {"quadtree", "grid"}) {
    const TriangleSurface one = QuadtreeFacer().mesh({a, b}, params(insertion), progress);
    const TriangleSurface two = QuadtreeFacer().mesh({a, b}, params(insertion), progress);
    CHECK(one.triangles == two.triangles);
    const TriangleSurface far =
        QuadtreeFacer().mesh({test::shifted(a, d), test::shifted(b, d)}, params(insertion), progress);
    // The plane's origin is the first boundary point, so the same 2D
    // problem is solved; node positions agree to rounding at 2e6 m.
    REQUIRE(far.triangles == one.triangles);
    for (std::size_t i = 0; i < one.vertices.size(); ++i) {
      CHECK(norm(far.vertices[i] - d - one.vertices[i]) < 1e-6);
    }
  }
}

TEST_CASE("bad faces give adit::Error naming the boundary", "[facer]") {
  SilentProgress progress;
  QuadtreeFacer f;
  Polyline open = rectangle("x", 0, 0, 2, 2, 1);
  open.closed = false;
  CHECK_THROWS_WITH(f.mesh({open}, {}, progress), Catch::Contains("'rect-x'"));
  Polyline bent = rectangle("y", 0, 0, 4, 4, 1);
  bent.points[3].z = 3;
  CHECK_THROWS_WITH(f.mesh({rectangle("x", 0, 0, 4, 4, 1), bent}, {}, progress), Catch::Contains("'rect-y'"));
  CHECK_THROWS_AS(f.mesh({rectangle("A", 0, 0, 4, 4, 1), rectangle("B", 0, 0, 4, 4, 1)}, {}, progress), Error);
  CHECK_THROWS_AS(f.mesh({}, {}, progress), Error);
  Polyline flat{"flat", "", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true};
  CHECK_THROWS_WITH(f.mesh({flat}, {}, progress), Catch::Contains("'flat'"));
  ParamValues tiny;
  tiny.set("element_size", 1e-5);
  CHECK_THROWS_AS(f.mesh({rectangle("x", 0, 0, 400, 400, 1)}, tiny, progress), Error);
}
