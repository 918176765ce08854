#include "meshcheck/mesh_check.h"
#include "meshcheck_test_util.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

namespace {
// All pairs between two surfaces, the slow way: the truth the
// bounding-box pruning must reproduce exactly.
std::size_t brute_force_between(const TriangleSurface& a, const TriangleSurface& b) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto tri = [](const TriangleSurface& s, const Triangle& t) {
    auto p = [&](std::uint32_t i) { return K::Point_3(s.vertices[i].x, s.vertices[i].y, s.vertices[i].z); };
    return K::Triangle_3(p(t[0]), p(t[1]), p(t[2]));
  };
  std::size_t count = 0;
  for (const Triangle& x : a.triangles)
    for (const Triangle& y : b.triangles) count += CGAL::do_intersect(tri(a, x), tri(b, y));
  return count;
}
}  // namespace

TEST_CASE("overlapping spheres: every intersecting pair, and only between them") {
  const auto a = asset_surface("icosphere_2.obj");
  const auto b = moved(asset_surface("icosphere_2.obj"), {1.1, 0.13, 0.07});
  auto report = check_mesh({a, b});
  const std::size_t truth = brute_force_between(a, b);
  REQUIRE(truth > 0);
  CHECK(report.intersecting_pair_count == truth);
  for (const auto& p : report.intersecting_pairs) {
    CHECK(p.first.surface == 0);
    CHECK(p.second.surface == 1);
  }
  CHECK(report.closed);
  CHECK_FALSE(report.valid());
}

TEST_CASE("separate and touching spheres") {
  const auto a = asset_surface("icosphere_2.obj");
  CHECK(check_mesh({a, moved(a, {2.5, 0, 0})}).intersecting_pair_count == 0);
  // node (1, 0, 0)? the icosphere has none there; use a shared node position:
  // moving by twice a node's position vector makes the spheres touch there
  const Vec3 n = a.vertices[0];
  auto touching = check_mesh({a, moved(a, 2.0 * n)});
  CHECK(touching.intersecting_pair_count > 0);
}

TEST_CASE("a node pushed through the far side makes a self-intersection") {
  auto s = asset_surface("icosphere_2.obj");
  s.vertices[0] = -1.3 * s.vertices[0];
  auto report = check_mesh({s});
  CHECK(report.intersecting_pair_count > 0);
  for (const auto& p : report.intersecting_pairs) CHECK(p.first.surface == 0);
}

TEST_CASE("neighbours sharing an edge intersect only when they fold onto each other") {
  TriangleSurface flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.2, 0.9, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};  // a flat square: neighbours only
  CHECK(check_mesh({flat}).intersecting_pair_count == 0);
  TriangleSurface folded = flat;
  folded.vertices[3] = {0.9, 0.2, 0};  // now on the same side of edge 0-2 as node 1
  CHECK(check_mesh({folded}).intersecting_pair_count == 1);
  TriangleSurface bent = flat;
  bent.vertices[3] = {0.9, 0.2, 0.5};  // same side but out of plane: no overlap
  CHECK(check_mesh({bent}).intersecting_pair_count == 0);
}

TEST_CASE("results are deterministic") {
  const auto a = asset_surface("icosphere_2.obj");
  const auto b = moved(a, {0.8, 0.3, -0.2});
  auto r1 = check_mesh({a, b});
  auto r2 = check_mesh({a, b});
  REQUIRE(r1.intersecting_pairs.size() == r2.intersecting_pairs.size());
  bool same = true;
  for (std::size_t i = 0; i < r1.intersecting_pairs.size(); ++i)
    same = same && r1.intersecting_pairs[i].first.triangle == r2.intersecting_pairs[i].first.triangle &&
           r1.intersecting_pairs[i].second.triangle == r2.intersecting_pairs[i].second.triangle;
  CHECK(same);
}
