// The defect list: one row per defect with its numbers, a frame around it
// and what to highlight; exact counts per kind when rows are capped. The
// shape measures against triangles whose values are known in closed form.
#include "meshcheck/defect_list.h"
#include "meshcheck/mesh_check.h"
#include "meshcheck/triangle_shape.h"
#include "meshcheck_test_util.h"

#include "core/geometry/point_box.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

namespace {

constexpr double kPi = 3.14159265358979323846;


std::size_t rows_of(const DefectList& list, DefectKind kind) {
  return std::size_t(std::count_if(list.rows.begin(), list.rows.end(), [&](const Defect& d) { return d.kind == kind; }));
}

const DefectGroup* group_of(const DefectList& list, DefectKind kind) {
  for (const DefectGroup& g : list.groups)
    if (g.kind == kind) return &g;
  return nullptr;
}

// A flat strip of n long thin triangles (each 10 x 1, aspect ratio
// sqrt(3) * 101 / 20 = 8.75), open at its border.
TriangleSurface thin_strip(int n) {
  TriangleSurface s;
  s.name = "strip";
  for (int i = 0; i <= n / 2; ++i) {
    s.vertices.push_back({double(i), 0, 0});
    s.vertices.push_back({double(i), 10, 0});
  }
  for (std::uint32_t i = 0; i < std::uint32_t(n) / 2; ++i) {
    s.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 1});
    s.triangles.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
  }
  return s;
}

}  // namespace

TEST_CASE("shape measures of triangles known in closed form", "[meshcheck][defects]") {
  // Equilateral: aspect ratio 1, every angle 60 degrees.
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, std::sqrt(3.0) / 2, 0};
  CHECK(triangle_aspect_ratio(a, b, c) == Approx(1.0).epsilon(1e-12));
  CHECK(triangle_min_angle_deg(a, b, c) == Approx(60.0).epsilon(1e-12));
  // Half of a 3 x 1 rectangle: L^2 = 10, A = 1.5, so sqrt(3) 10 / 6; the
  // smallest angle is atan(1/3).
  const Vec3 p{0, 0, 0}, q{3, 0, 0}, r{3, 1, 0};
  CHECK(triangle_aspect_ratio(p, q, r) == Approx(std::sqrt(3.0) * 10 / 6).epsilon(1e-12));
  CHECK(triangle_min_angle_deg(p, q, r) == Approx(std::atan(1.0 / 3.0) * 180 / kPi).epsilon(1e-12));
  // A repeated corner: infinite aspect ratio, zero angle.
  CHECK(std::isinf(triangle_aspect_ratio(p, p, r)));
  CHECK(triangle_min_angle_deg(p, p, r) == Approx(0.0).margin(1e-12));

  // The limit angle: the isosceles triangle with that apex angle has
  // exactly the limit aspect ratio, and any narrower apex is over it.
  for (double limit : {1.5, 3.0, 10.0}) {
    const double apex = min_angle_for_aspect_limit(limit) * kPi / 180;
    const Vec3 tip{0, 0, 0}, left{std::cos(apex / 2), -std::sin(apex / 2), 0}, right{std::cos(apex / 2), std::sin(apex / 2), 0};
    CHECK(triangle_aspect_ratio(tip, left, right) == Approx(limit).epsilon(1e-9));
  }
  CHECK(min_angle_for_aspect_limit(3.0) == Approx(16.78).margin(0.01));
  CHECK(min_angle_for_aspect_limit(1.0) == Approx(60.0).epsilon(1e-12));
}

TEST_CASE("the measures agree with check_mesh's statistics", "[meshcheck][defects]") {
  const TriangleSurface s = asset_surface("cylinder.obj");
  double worst = 0, smallest = 180;
  for (const Triangle& t : s.triangles) {
    worst = std::max(worst, triangle_aspect_ratio(s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
    smallest = std::min(smallest, triangle_min_angle_deg(s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
  }
  const MeshCheckReport report = check_mesh({s});
  // Same formulas, different order of operations: rounding only.
  CHECK(worst == Approx(report.max_aspect_ratio).epsilon(1e-12));
  CHECK(smallest == Approx(report.min_angle_deg).epsilon(1e-12));
}

TEST_CASE("a valid mesh has no defect rows", "[meshcheck][defects]") {
  const std::vector<TriangleSurface> surfaces{asset_surface("icosphere_2.obj")};
  const DefectList list = defect_list(check_mesh(surfaces), surfaces);
  CHECK(list.rows.empty());
  CHECK(list.groups.empty());
  CHECK(list.total() == 0);
}

TEST_CASE("a hole is one row: its rim walked as a loop, framed and highlighted whole", "[meshcheck][defects]") {
  TriangleSurface s = asset_surface("icosphere_1.obj");
  s.name = "stope";
  const Triangle removed = s.triangles[7];
  s.triangles.erase(s.triangles.begin() + 7);
  const std::vector<TriangleSurface> surfaces{s};
  const MeshCheckReport report = check_mesh(surfaces);
  CHECK(report.open_edge_count == 3);
  CHECK(report.open_boundary_count == 1);
  const DefectList list = defect_list(report, surfaces);
  REQUIRE(rows_of(list, DefectKind::OpenEdge) == 1);
  REQUIRE(group_of(list, DefectKind::OpenEdge));
  CHECK(group_of(list, DefectKind::OpenEdge)->count == 1);
  const Defect& d = list.rows.front();
  // The rim is exactly the removed triangle's three sides, walked from its
  // lowest node: each edge starts where the one before ended.
  REQUIRE(d.edges.size() == 3);
  std::vector<std::uint32_t> corners(removed.begin(), removed.end());
  std::sort(corners.begin(), corners.end());
  for (const MeshEdge& e : d.edges) {
    const bool side = std::count(removed.begin(), removed.end(), e.a) && std::count(removed.begin(), removed.end(), e.b);
    CHECK(side);
  }
  const OpenBoundary& rim = report.open_boundaries.front();
  CHECK(rim.loop);
  REQUIRE(rim.nodes.size() == 3);
  CHECK(rim.nodes.front() == corners.front());
  for (std::size_t i = 0; i < 3; ++i) {
    const MeshEdge& e = rim.edges[i];
    const std::uint32_t from = rim.nodes[i], to = rim.nodes[(i + 1) % 3];
    CHECK(((e.a == from && e.b == to) || (e.a == to && e.b == from)));
  }
  CHECK(d.text == "'stope' has a hole: 3 open edges around nodes " + std::to_string(rim.nodes[0]) + ", " +
                      std::to_string(rim.nodes[1]) + ", " + std::to_string(rim.nodes[2]));
  // Framed on the rim: centred in its box, the radius 1.25 times the box's
  // half-diagonal, so a little around it shows.
  PointBox box;
  for (std::uint32_t v : removed) box.add(s.vertices[v]);
  CHECK(distance(d.location, box.centre()) < 1e-12);
  CHECK(d.radius == Approx(1.25 * 0.5 * box.diagonal()).epsilon(1e-12));
}

TEST_CASE("two holes are two rows, holes touching at a node one boundary", "[meshcheck][defects]") {
  TriangleSurface s = asset_surface("icosphere_2.obj");
  s.name = "drift";
  auto shared_count = [](const Triangle& x, const Triangle& y) {
    int n = 0;
    for (std::uint32_t a : x) n += int(std::count(y.begin(), y.end(), a));
    return n;
  };
  // Two triangles with no node in common: two loops of three edges each.
  TriangleSurface two = s;
  REQUIRE(shared_count(s.triangles.front(), s.triangles.back()) == 0);
  two.triangles.pop_back();
  two.triangles.erase(two.triangles.begin());
  const MeshCheckReport report = check_mesh({two});
  CHECK(report.open_edge_count == 6);
  CHECK(report.open_boundary_count == 2);
  REQUIRE(report.open_boundaries.size() == 2);
  for (const OpenBoundary& b : report.open_boundaries) {
    CHECK(b.loop);
    CHECK(b.edges.size() == 3);
  }
  CHECK(rows_of(defect_list(report, {two}), DefectKind::OpenEdge) == 2);

  // Two triangles that share exactly one node: six open edges meeting at
  // that node, one boundary but not a simple loop.
  std::size_t touching = 1;
  while (touching < s.triangles.size() && shared_count(s.triangles[0], s.triangles[touching]) != 1) ++touching;
  REQUIRE(touching < s.triangles.size());
  TriangleSurface bow = s;
  bow.triangles.erase(bow.triangles.begin() + long(touching));
  bow.triangles.erase(bow.triangles.begin());
  const MeshCheckReport bow_report = check_mesh({bow});
  CHECK(bow_report.open_edge_count == 6);
  CHECK(bow_report.open_boundary_count == 1);
  REQUIRE(bow_report.open_boundaries.size() == 1);
  CHECK_FALSE(bow_report.open_boundaries[0].loop);
  CHECK(bow_report.open_boundaries[0].nodes.size() == 5);
  const DefectList bow_list = defect_list(bow_report, {bow});
  REQUIRE(rows_of(bow_list, DefectKind::OpenEdge) == 1);
  CHECK(bow_list.rows[0].text.find("'drift' has an open boundary: 6 open edges, nodes ") == 0);
}

TEST_CASE("a reversed surface is one row framing the whole surface", "[meshcheck][defects]") {
  TriangleSurface s = moved(asset_surface("icosphere_1.obj"), {478000, 6772000, -900});
  s.name = "sphere";
  for (Triangle& t : s.triangles) std::swap(t[1], t[2]);
  const std::vector<TriangleSurface> surfaces{s};
  const DefectList list = defect_list(check_mesh(surfaces), surfaces);
  REQUIRE(rows_of(list, DefectKind::MisorientedSurface) == 1);
  const Defect& d = list.rows.front();
  CHECK(d.whole_surface);
  CHECK(d.text == "'sphere': normals point into the opening, not into the rock");
  // The unit icosphere's box is centred at the offset; its half-diagonal
  // is at most sqrt(3), so the frame radius is 1.25 times that at most.
  CHECK(distance(d.location, {478000, 6772000, -900}) < 1e-6);
  CHECK(d.radius > 1.0);
  CHECK(d.radius <= 1.25 * std::sqrt(3.0) + 1e-9);
}

TEST_CASE("overlapping surfaces list intersecting pairs with both triangles", "[meshcheck][defects]") {
  TriangleSurface first = asset_surface("icosphere_2.obj");
  first.name = "west";
  TriangleSurface second = moved(asset_surface("icosphere_2.obj"), {1.2, 0, 0});
  second.name = "east";
  const std::vector<TriangleSurface> surfaces{first, second};
  const MeshCheckReport report = check_mesh(surfaces);
  REQUIRE(report.intersecting_pair_count > 0);
  const DefectList list = defect_list(report, surfaces);
  CHECK(group_of(list, DefectKind::Intersection)->count == report.intersecting_pair_count);
  for (const Defect& d : list.rows) {
    if (d.kind != DefectKind::Intersection) continue;
    REQUIRE(d.triangles.size() == 2);
    CHECK(d.triangles[0].surface != d.triangles[1].surface);
    CHECK(d.text.find("'west' triangle ") == 0);
    CHECK(d.text.find(" intersects 'east' triangle ") != std::string::npos);
    // Unit spheres 1.2 apart meet on the plane x = 0.6.
    CHECK(d.location.x == Approx(0.6).margin(0.3));
  }
}

TEST_CASE("long lists are capped, counts stay exact, worst first", "[meshcheck][defects]") {
  const std::vector<TriangleSurface> surfaces{thin_strip(600)};
  const MeshCheckReport report = check_mesh(surfaces);
  REQUIRE(report.over_limit_count == 600);
  DefectListOptions options;
  options.rows_per_kind = 25;
  const DefectList list = defect_list(report, surfaces, options);
  const DefectGroup* g = group_of(list, DefectKind::AspectRatio);
  REQUIRE(g);
  CHECK(g->count == 600);
  CHECK(g->listed == 25);
  CHECK(rows_of(list, DefectKind::AspectRatio) == 25);
  // The strip's border is open too: one loop round its two long sides and
  // two ends, one row.
  CHECK(report.open_boundary_count == 1);
  CHECK(group_of(list, DefectKind::OpenEdge)->count == 1);
  CHECK(rows_of(list, DefectKind::OpenEdge) == 1);
  CHECK(list.rows.front().edges.size() == report.open_edge_count);
  CHECK(list.total() == 1 + 600);
  const std::string expected = ": aspect ratio " + std::string("8.75") + " (limit 3)";
  for (const Defect& d : list.rows)
    if (d.kind == DefectKind::AspectRatio) CHECK(d.text.find(expected) != std::string::npos);
}

TEST_CASE("a NaN node and a duplicate node get finite frames", "[meshcheck][defects]") {
  TriangleSurface s = asset_surface("box.obj");
  s.vertices.push_back(s.vertices[0]);  // a duplicate of node 0 ...
  s.triangles[0][0] = std::uint32_t(s.vertices.size() - 1);  // ... used instead of it once
  TriangleSurface bad = asset_surface("icosphere_0.obj");
  bad.name = "bad";
  bad.vertices[3].x = std::numeric_limits<double>::quiet_NaN();
  const std::vector<TriangleSurface> surfaces{s, bad};
  const DefectList list = defect_list(check_mesh(surfaces), surfaces);
  REQUIRE(rows_of(list, DefectKind::DuplicateNode) >= 1);
  REQUIRE(rows_of(list, DefectKind::NonfiniteNode) == 1);
  for (const Defect& d : list.rows) {
    INFO(d.text);
    CHECK(std::isfinite(d.location.x));
    CHECK(std::isfinite(d.location.y));
    CHECK(std::isfinite(d.location.z));
    CHECK(d.radius > 0);
    if (d.kind == DefectKind::DuplicateNode) {
      CHECK(d.nodes.size() == 2);
      CHECK(distance(d.location, s.vertices[0]) < 1e-12);
    }
    if (d.kind == DefectKind::NonfiniteNode) CHECK(d.text == "'bad' node 3 has a NaN or infinite coordinate");
  }
}
