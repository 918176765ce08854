#include "readers.h"
#include "surface_reader.h"
#include "surface_test_util.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::viz;
using namespace adit::surface_io::test;

namespace {
ImportedData off(const std::string& text) {
  SilentProgress progress;
  return read_off("m.off", text, progress);
}
}  // namespace

TEST_CASE("OFF box asset matches the OBJ box") {
  SilentProgress progress;
  auto a = read_surface_file(asset("box.off"), AxisMapping(), progress);
  auto b = read_surface_file(asset("box.obj"), AxisMapping(), progress);
  REQUIRE(a.surfaces.size() == 1);
  CHECK(a.surfaces[0].vertices.size() == b.surfaces[0].vertices.size());
  CHECK(a.surfaces[0].triangles == b.surfaces[0].triangles);
  CHECK(closed_and_consistent(a.surfaces[0]));
}

TEST_CASE("OFF with comments, counts on the header line, colours and quads") {
  auto data = off(
      "COFF 4 2 0 # a square\n"
      "0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 0 0 0 0\n0 1 0 1 1 1 1\n"
      "# faces\n3 0 1 2 0.5 0.5 0.5\n3 0 2 3\n");
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].triangles.size() == 2);
  auto quad = off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  CHECK(quad.surfaces[0].triangles.size() == 2);
}

TEST_CASE("OFF headers are checked against the file size") {
  CHECK_THROWS_WITH(off("OFF\n1000000000 1 0\n0 0 0\n"),
                    Catch::Contains("m.off:2: counts 1000000000 vertices"));
  CHECK_THROWS_WITH(off("OFF\n3 99999999999999999999 0\n"), Catch::Contains("m.off:2: face count"));
  CHECK_THROWS_WITH(off("OFF\n-3 1 0\n"), Catch::Contains("m.off:2: counts"));
}

TEST_CASE("OFF errors name the line") {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  CHECK_THROWS_WITH(off(head + "3 0 1 7\n"), "m.off:6: face index 7 out of range (3 vertices)");
  CHECK_THROWS_WITH(off(head + "4 0 1 2\n"), "m.off:6: face announces 4 corners, line holds 3 numbers");
  CHECK_THROWS_WITH(off("OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n"),
                    "m.off:4: z coordinate 'inf' is not a finite number");
  CHECK_THROWS_WITH(off("PLY\n"), Catch::Contains("m.off:1: expected the OFF keyword"));
  CHECK_THROWS_WITH(off("OFF BINARY\n"), Catch::Contains("binary OFF is not supported"));
  // a comment pads the file so the counts pass the size check
  CHECK_THROWS_WITH(off("OFF\n3 1 0\n0 0 0\n# padding padding padding\n"),
                    Catch::Contains("file ends after 1 of 3 vertices"));
}
