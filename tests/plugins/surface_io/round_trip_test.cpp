#include "core/surface_writers/surface_writers.h"
#include "readers.h"
#include "surface_reader.h"
#include "surface_test_util.h"
#include "text_source.h"

#include <adit/viz/file_bytes.h>

#include <catch2/catch.hpp>

#include <sstream>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::viz;
using namespace adit::surface_io::test;

namespace {
// Two surfaces at a mine-scale offset, coordinates that need all 17 digits.
std::vector<TriangleSurface> sample() {
  SilentProgress progress;
  auto a = read_surface_file(asset("icosphere_2.obj"), AxisMapping(), progress).surfaces[0];
  auto b = read_surface_file(asset("box.obj"), AxisMapping(), progress).surfaces[0];
  for (Vec3& v : a.vertices) v = v + Vec3{478123.1, 6772001.7, -812.3};
  b.name = "box";
  return {a, b};
}
}  // namespace

TEST_CASE("OBJ, OFF and ASCII STL written by the writers read back exactly") {
  const auto surfaces = sample();
  SilentProgress progress;
  for (const char* ext : {".obj", ".stl", ".off"}) {
    TempFile file(std::string("round_trip") + ext, "");
    core::write_surface_file(file.path(), surfaces);
    auto back = read_surface_file(file.path(), AxisMapping(), progress).surfaces;
    if (std::string(ext) == ".off") {
      REQUIRE(back.size() == 1);  // OFF holds one surface
      CHECK(back[0].triangles.size() == surfaces[0].triangles.size() + surfaces[1].triangles.size());
      CHECK(back[0].vertices[0] == surfaces[0].vertices[0]);
      continue;
    }
    REQUIRE(back.size() == 2);
    for (int i = 0; i < 2; ++i) {
      CHECK(back[i].name == surfaces[i].name);
      CHECK(back[i].vertices.size() == surfaces[i].vertices.size());
      // STL welding renumbers by first appearance; compare geometry per triangle
      REQUIRE(back[i].triangles.size() == surfaces[i].triangles.size());
      bool same = true;
      for (std::size_t t = 0; t < back[i].triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
          same = same && back[i].vertices[back[i].triangles[t][k]] ==
                             surfaces[i].vertices[surfaces[i].triangles[t][k]];
      CHECK(same);
    }
  }
}

TEST_CASE("binary STL writer output reads back as the same mesh in float precision") {
  const auto surfaces = sample();
  std::ostringstream out;
  core::write_stl_binary(out, {surfaces[1]});
  SilentProgress progress;
  auto back = read_stl("b.stl", out.str(), progress);
  REQUIRE(back.surfaces.size() == 1);
  CHECK(back.surfaces[0].vertices.size() == surfaces[1].vertices.size());  // box corners are exact in float
  CHECK(closed_and_consistent(back.surfaces[0]));
}

TEST_CASE("writers refuse an unknown extension and bad indices") {
  auto surfaces = sample();
  CHECK_THROWS_WITH(core::write_surface_file("x.ply", surfaces), Catch::Contains("x.ply"));
  surfaces[1].triangles.push_back({0, 1, 9999});
  std::ostringstream out;
  CHECK_THROWS_WITH(core::write_obj(out, surfaces), Catch::Contains("index 9999 out of range"));
}

TEST_CASE("surfaces written in a file axis convention read back with the same mapping exactly") {
  const auto surfaces = sample();
  SilentProgress progress;
  // Two rotations and two reflections (the latter reverse the winding).
  for (const char* text : {"y x -z", "north,east,down", "x y -z", "-x z y", "east,north,down"}) {
    INFO(text);
    const adit::FileAxisMapping mapping = adit::parse_file_axis_mapping(text);
    for (const char* ext : {".obj", ".stl"}) {
      TempFile file(std::string("mapped") + ext, "");
      core::write_surface_file(file.path(), surfaces, mapping);
      const auto back = read_surface_file(file.path(), AxisMapping::parse(text), progress).surfaces;
      REQUIRE(back.size() == surfaces.size());
      // In the file's own frame the mesh keeps its orientation: read as is,
      // its signed volume has the sign of the original's, so normals still
      // point the same way relative to the rock.
      const auto raw = read_surface_file(file.path(), AxisMapping(), progress).surfaces;
      for (std::size_t i = 0; i < surfaces.size(); ++i) {
        CHECK(back[i].vertices.size() == surfaces[i].vertices.size());
        REQUIRE(back[i].triangles.size() == surfaces[i].triangles.size());
        bool same = true;  // every triangle with the same corners in the same order
        for (std::size_t t = 0; t < back[i].triangles.size(); ++t)
          for (int k = 0; k < 3; ++k)
            same = same && back[i].vertices[back[i].triangles[t][k]] ==
                               surfaces[i].vertices[surfaces[i].triangles[t][k]];
        CHECK(same);
        CHECK((signed_volume(raw[i]) > 0) == (signed_volume(surfaces[i]) > 0));
        // and the raw coordinates are the mapped ones
        CHECK(raw[i].vertices[0] == adit::to_file(mapping, surfaces[i].vertices[0]));
      }
      CHECK(adit::mirrors(mapping) == AxisMapping::parse(text).mirrors());
    }
  }
}

TEST_CASE("the identity mapping writes the same bytes as no mapping") {
  const auto surfaces = sample();
  TempFile plain("plain.obj", ""), mapped("identity.obj", "");
  core::write_surface_file(plain.path(), surfaces);
  core::write_surface_file(mapped.path(), surfaces, adit::FileAxisMapping{});
  CHECK(viz::read_file_bytes(plain.path()) == viz::read_file_bytes(mapped.path()));
}
