#include "surface_reader.h"
#include "surface_test_util.h"

#include <adit/viz/axis_mapping.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::viz;
using namespace adit::surface_io::test;

TEST_CASE("axis mapping north-east-down to east-north-up") {
  // A file with x = north, y = east, z = down: model east = file y, model
  // north = file x, model up = -file z.
  AxisMapping m = AxisMapping::parse("y x -z");
  CHECK(m.to_model({1, 2, 3}) == Vec3{2, 1, -3});
  CHECK(m.to_file(m.to_model({1, 2, 3})) == Vec3{1, 2, 3});
  // swapping two axes (a reflection) and negating one (another) is a rotation
  CHECK_FALSE(m.mirrors());
  CHECK(AxisMapping::parse("y,x,z").mirrors());
  CHECK(AxisMapping::parse("x y z").is_identity());
  CHECK_THROWS_WITH(AxisMapping::parse("x x z"), Catch::Contains("used twice"));
  CHECK_THROWS_WITH(AxisMapping::parse("x y"), Catch::Contains("expected three axes"));
  CHECK_THROWS_WITH(AxisMapping::parse("a b c"), Catch::Contains("axis mapping 'a b c'"));
}

TEST_CASE("a mirroring axis mapping keeps surfaces outward") {
  SilentProgress progress;
  for (const char* axes : {"y x z", "x y -z", "-z y x", "y x -z"}) {
    auto data = read_surface_file(asset("icosphere_1.obj"), AxisMapping::parse(axes, 0.001), progress);
    // volume scales with the cube of the unit factor and stays positive
    auto plain = read_surface_file(asset("icosphere_1.obj"), AxisMapping(), progress);
    CHECK(signed_volume(data.surfaces[0]) ==
          Approx(1e-9 * signed_volume(plain.surfaces[0])).epsilon(1e-12));
  }
  CHECK(metres_per_unit("ft") == 0.3048);
  CHECK_THROWS_WITH(metres_per_unit("furlong"), Catch::Contains("furlong"));
}
