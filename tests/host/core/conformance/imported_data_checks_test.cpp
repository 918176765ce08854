// The checks on imported data find each kind of defect and name the entity.
#include "core/conformance/imported_data_checks.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace adit;
using namespace adit::core::conformance;

namespace {

ImportedData valid() {
  ImportedData data;
  TriangleSurface s;
  s.name = "roof";
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}};
  s.point_fields.set({"depth", FieldKind::Scalar, "m", {1, 2, 3}});
  data.surfaces.push_back(s);
  data.polylines.push_back({"drive", "TUNNEL", {{0, 0, 0}, {5, 0, 0}}, false});
  PointSet events;
  events.name = "events";
  events.positions = {{1, 1, 1}};
  events.attributes.set({"magnitude", FieldKind::Scalar, "", {1.5}});
  data.point_sets.push_back(events);
  return data;
}

}  // namespace

TEST_CASE("valid data has no problem and counts its entities") {
  CHECK(find_problem(valid()).empty());
  CHECK(entity_count(valid()) == 3);
  CHECK(find_difference(valid(), valid()).empty());
}

TEST_CASE("each defect is found and names the entity") {
  ImportedData bad_index = valid();
  bad_index.surfaces[0].triangles[0][2] = 3;
  CHECK(find_problem(bad_index) == "surface 'roof' (#0): triangle 0 uses vertex 3 of 3");

  ImportedData nan_point = valid();
  nan_point.polylines[0].points[1].y = std::numeric_limits<double>::quiet_NaN();
  CHECK(find_problem(nan_point) == "polyline 'drive' (#0): point 1 is not finite (NaN or infinite)");

  ImportedData infinite = valid();
  infinite.point_sets[0].positions[0].z = std::numeric_limits<double>::infinity();
  CHECK(find_problem(infinite) == "point set 'events' (#0): point 0 is not finite (NaN or infinite)");

  ImportedData short_field = valid();
  short_field.surfaces[0].point_fields.fields[0].values.pop_back();
  CHECK(find_problem(short_field) == "surface 'roof' (#0): field 'depth' has 2 values for 3 vertices of 1 components");

  ImportedData short_attribute = valid();
  short_attribute.point_sets[0].attributes.fields[0].values.clear();
  CHECK(find_problem(short_attribute) == "point set 'events' (#0): field 'magnitude' has 0 values for 1 points of 1 components");
}

TEST_CASE("differences between two reads are found") {
  ImportedData moved = valid();
  moved.surfaces[0].vertices[0].x = 1e-300;
  CHECK(find_difference(valid(), moved) == "surface #0 differs");
  ImportedData renamed = valid();
  renamed.polylines[0].layer = "0";
  CHECK(find_difference(valid(), renamed) == "polyline #0 differs");
  ImportedData warned = valid();
  warned.warnings.push_back("skipped a TEXT entity");
  CHECK(find_difference(valid(), warned) == "different warnings");
}
