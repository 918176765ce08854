#include "meshcheck/mesh_check.h"
#include "meshcheck_test_util.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

TEST_CASE("the example assets pass every check") {
  for (const char* name : {"icosphere_0.obj", "icosphere_1.obj", "icosphere_2.obj",
                           "icosphere_3.obj", "cylinder.obj", "box.obj"}) {
    INFO(name);
    auto report = check_mesh({asset_surface(name)});
    CHECK(report.closed);
    CHECK(report.misoriented_surfaces.empty());
    CHECK(report.intersecting_pair_count == 0);
    CHECK(report.duplicate_count == 0);
    CHECK(report.degenerate_count == 0);
    CHECK(report.max_aspect_ratio <= 3.0);
    CHECK(report.valid());
  }
}

TEST_CASE("checks are invariant to a mine-scale offset and to scale") {
  // 1e6 m offsets and millimetre scale: the same verdict and statistics.
  // Moving rounds each coordinate to half an ulp of the offset, so the
  // shape measures may change by about 10 ulp(offset) / (scale * shortest
  // edge, 0.25 for this sphere) relative.
  const auto base = check_mesh({asset_surface("icosphere_2.obj")});
  for (auto [offset, scale] : {std::pair<Vec3, double>{{478000, 6772000, -900}, 1.0},
                               {{1e6, 1e6, 1e6}, 1e-3}, {{0, 0, 0}, 1e3}}) {
    auto report = check_mesh({moved(asset_surface("icosphere_2.obj"), offset, scale)});
    CHECK(report.valid());
    const double far = std::max({std::abs(offset.x), std::abs(offset.y), std::abs(offset.z), 1.0});
    // (at least 1e-13: scaling alone rounds every coordinate)
    const double tolerance =
        std::max(1e-13, 10 * std::numeric_limits<double>::epsilon() * far / (scale * 0.25));
    CHECK(report.max_aspect_ratio == Approx(base.max_aspect_ratio).epsilon(tolerance));
    CHECK(report.min_angle_deg == Approx(base.min_angle_deg).epsilon(tolerance));
  }
}

TEST_CASE("a removed triangle leaves three open edges") {
  auto s = asset_surface("icosphere_1.obj");
  s.triangles.erase(s.triangles.begin() + 7);
  auto report = check_mesh({s});
  CHECK_FALSE(report.closed);
  CHECK(report.open_edge_count == 3);
  CHECK(report.misoriented_surfaces.empty());  // an open surface has no volume sign to judge
  CHECK_FALSE(report.valid());
}

TEST_CASE("a repeated triangle makes three non-manifold edges and an intersection") {
  auto s = asset_surface("icosphere_1.obj");
  s.triangles.push_back(s.triangles[3]);
  auto report = check_mesh({s});
  CHECK_FALSE(report.closed);
  CHECK(report.nonmanifold_edge_count == 3);
  REQUIRE(report.intersecting_pair_count == 1);
  CHECK(report.intersecting_pairs[0].first.triangle == 3);
  CHECK(report.intersecting_pairs[0].second.triangle == 80);
}

TEST_CASE("one flipped triangle is inconsistent, orient_into_rock repairs it") {
  std::vector<TriangleSurface> surfaces{asset_surface("icosphere_2.obj")};
  std::swap(surfaces[0].triangles[11][1], surfaces[0].triangles[11][2]);
  auto report = check_mesh(surfaces);
  CHECK(report.closed);
  CHECK(report.inconsistent_edge_count == 3);
  CHECK(report.misoriented_surfaces == std::vector<std::uint32_t>{0});
  CHECK(orient_into_rock(surfaces) == 1);
  CHECK(check_mesh(surfaces).valid());
}

TEST_CASE("an inward surface is misoriented and is turned outward") {
  std::vector<TriangleSurface> surfaces{asset_surface("box.obj"), asset_surface("icosphere_1.obj")};
  surfaces[1] = moved(surfaces[1], {10, 0, 0});
  for (Triangle& t : surfaces[1].triangles) std::swap(t[0], t[1]);
  auto report = check_mesh(surfaces);
  CHECK(report.inconsistent_edge_count == 0);
  CHECK(report.misoriented_surfaces == std::vector<std::uint32_t>{1});
  CHECK(orient_into_rock(surfaces) == 80);
  CHECK(check_mesh(surfaces).valid());
  CHECK(orient_into_rock(surfaces) == 0);  // already right: nothing to do
}
