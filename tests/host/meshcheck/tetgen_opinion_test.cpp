#include "meshcheck/mesh_check.h"
#include "meshcheck/tetgen_opinion.h"
#include "meshcheck_test_util.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

TEST_CASE("TetGen agrees with the CGAL check on an intersecting and a clean model") {
  const auto a = asset_surface("icosphere_2.obj");
  // general position (no shared node positions), see tetgen_opinion.h
  const std::vector<TriangleSurface> crossing{a, moved(a, {1.1, 0.13, 0.07})};
  const std::vector<TriangleSurface> clean{a, moved(a, {2.5, 0.13, 0.07})};
  auto t_cross = tetgen_intersection_opinion(crossing);
  auto t_clean = tetgen_intersection_opinion(clean);
  REQUIRE(t_cross.ran);
  REQUIRE(t_clean.ran);
  CHECK(t_clean.intersecting_pairs == 0);
  CHECK(check_mesh(clean).intersecting_pair_count == 0);
  CHECK(t_cross.intersecting_pairs > 0);
  // TetGen counts pairs its own way (see tetgen_opinion.h); the triangles
  // involved must be exactly the same set.
  auto cgal_triangles = triangles_in_pairs(check_mesh(crossing));
  REQUIRE(t_cross.intersecting_triangles.size() == cgal_triangles.size());
  bool same = true;
  for (std::size_t i = 0; i < cgal_triangles.size(); ++i)
    same = same && cgal_triangles[i].surface == t_cross.intersecting_triangles[i].surface &&
           cgal_triangles[i].triangle == t_cross.intersecting_triangles[i].triangle;
  CHECK(same);
}

TEST_CASE("TetGen opinion on a self-intersecting surface") {
  auto s = asset_surface("icosphere_2.obj");
  s.vertices[0] = -1.3 * s.vertices[0];
  auto opinion = tetgen_intersection_opinion({s});
  REQUIRE(opinion.ran);
  CHECK(opinion.intersecting_pairs > 0);
  CHECK(opinion.intersecting_triangles.size() == triangles_in_pairs(check_mesh({s})).size());
}

TEST_CASE("a missing TetGen program is reported, not fatal") {
  auto opinion = tetgen_intersection_opinion({asset_surface("box.obj")}, "/nonexistent/tetgen");
  CHECK_FALSE(opinion.ran);
  CHECK_FALSE(opinion.message.empty());
}
