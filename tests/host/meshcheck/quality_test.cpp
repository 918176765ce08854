#include "meshcheck/mesh_check.h"
#include "meshcheck_test_util.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

namespace {
TriangleSurface single(Vec3 a, Vec3 b, Vec3 c) {
  TriangleSurface s;
  s.vertices = {a, b, c};
  s.triangles = {{0, 1, 2}};
  return s;
}
}  // namespace

TEST_CASE("aspect ratio and minimum angle of known triangles") {
  // Closed forms: equilateral scores 1 and 60 degrees; the half of a 3:1
  // rectangle scores sqrt(3) * 10 / (4 * 1.5) with angle atan(1/3).
  auto eq = check_mesh({single({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0})});
  CHECK(eq.max_aspect_ratio == Approx(1.0).epsilon(1e-14));
  CHECK(eq.min_angle_deg == Approx(60.0).epsilon(1e-13));
  auto r3 = check_mesh({single({0, 0, 0}, {3, 0, 0}, {3, 1, 0})});
  CHECK(r3.max_aspect_ratio == Approx(std::sqrt(3.0) * 10 / 6).epsilon(1e-14));
  CHECK(r3.min_angle_deg == Approx(std::atan(1.0 / 3) * 180 / std::acos(-1.0)).epsilon(1e-13));
  CHECK(r3.over_limit_count == 0);
  auto r4 = check_mesh({single({0, 0, 0}, {4, 0, 0}, {4, 1, 0})});
  CHECK(r4.over_limit_count == 1);  // 4:1 exceeds the default limit 3
  CHECK(r4.worst_aspect_ratio.size() == 1);
}

TEST_CASE("degenerate triangles are reported and left out of the statistics") {
  auto s = asset_surface("icosphere_1.obj");
  const auto n = static_cast<std::uint32_t>(s.vertices.size());
  s.vertices.push_back(0.5 * (s.vertices[0] + s.vertices[1]));  // on the segment 0-1
  s.triangles.push_back({0, 1, n});   // collinear
  s.triangles.push_back({2, 2, 3});   // repeated node
  auto report = check_mesh({s});
  CHECK(report.degenerate_count == 2);
  CHECK(report.max_aspect_ratio < 3);
}

TEST_CASE("duplicate nodes, non-finite coordinates and bad indices") {
  auto s = asset_surface("icosphere_1.obj");
  s.vertices.push_back(s.vertices[5]);  // node 42 duplicates node 5
  auto dup = check_mesh({s});
  REQUIRE(dup.duplicate_count == 1);
  CHECK(dup.duplicate_nodes[0].kept.node == 5);
  CHECK(dup.duplicate_nodes[0].duplicate.node == 42);

  auto t = asset_surface("icosphere_1.obj");
  t.vertices[3].y = std::numeric_limits<double>::quiet_NaN();
  t.vertices[4].z = std::numeric_limits<double>::infinity();
  auto bad = check_mesh({t});
  CHECK(bad.nonfinite_count == 2);
  CHECK_FALSE(bad.valid());

  auto u = asset_surface("icosphere_1.obj");
  u.triangles[0][1] = 1000;
  auto idx = check_mesh({u});
  CHECK(idx.invalid_count == 1);
  CHECK_FALSE(idx.closed);
}
