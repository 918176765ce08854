#include "meshcheck/mesh_check.h"
#include "meshcheck/report_json.h"
#include "meshcheck_test_util.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

TEST_CASE("the JSON report has the documented keys and values") {
  auto s = asset_surface("icosphere_1.obj");
  s.triangles.erase(s.triangles.begin());
  auto json = report_to_json(check_mesh({s}), {"sphere"});
  for (const char* key : {"closed", "open_edges", "nonmanifold_edges", "misoriented_surfaces",
                          "intersecting_pairs", "degenerate_triangles", "duplicate_nodes",
                          "max_aspect_ratio", "min_angle_deg", "node_count", "triangle_count"})
    CHECK(json.contains(key));
  CHECK(json["closed"] == false);
  CHECK(json["valid"] == false);
  CHECK(json["open_edges"].size() == 3);
  CHECK(json["triangle_count"] == 79);
  CHECK(json["node_count"] == 42);
  CHECK(json["surfaces"][0] == "sphere");
}
