#include "readers.h"
#include "surface_test_util.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

using namespace adit;
using namespace adit::surface_io;
using namespace adit::surface_io::test;

namespace {

// The 12 triangles of the unit cube, outward, corners listed per triangle
// as STL stores them (8 distinct points).
std::vector<std::array<Vec3, 3>> cube_facets() {
  const Vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<std::array<Vec3, 3>> out;
  for (auto& t : f) out.push_back({p[t[0]], p[t[1]], p[t[2]]});
  return out;
}

void put_u32(std::string& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(char((v >> (8 * i)) & 0xFF));
}
void put_f32(std::string& b, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(b, bits);
}

// Written byte by byte here (little-endian) rather than with our writer, so
// the reader is checked against the format, not against ourselves.
std::string binary_stl(const std::vector<std::array<Vec3, 3>>& facets, const std::string& header,
                       std::uint32_t announced) {
  std::string b = header;
  b.resize(80, ' ');
  put_u32(b, announced);
  for (const auto& f : facets) {
    for (int k = 0; k < 3; ++k) put_f32(b, 0.0f);
    for (const Vec3& v : f) {
      put_f32(b, float(v.x));
      put_f32(b, float(v.y));
      put_f32(b, float(v.z));
    }
    b += std::string(2, '\0');
  }
  return b;
}

std::string ascii_stl(const std::vector<std::array<Vec3, 3>>& facets, const std::string& name) {
  std::string s = "solid " + name + "\n";
  for (const auto& f : facets) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const Vec3& v : f)
      s += "   vertex " + std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid " + name + "\n";
}

ImportedData stl(const std::string& bytes) {
  SilentProgress progress;
  return read_stl("c.stl", bytes, progress);
}

}  // namespace

TEST_CASE("binary STL corners are welded into a closed shared-node cube") {
  auto data = stl(binary_stl(cube_facets(), "binary cube", 12));
  REQUIRE(data.surfaces.size() == 1);
  const auto& s = data.surfaces[0];
  CHECK(s.vertices.size() == 8);
  CHECK(s.triangles.size() == 12);
  CHECK(closed_and_consistent(s));
  CHECK(signed_volume(s) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("a binary STL whose header starts with 'solid' is still read as binary") {
  auto data = stl(binary_stl(cube_facets(), "solid looks like ascii", 12));
  CHECK(data.surfaces[0].vertices.size() == 8);
}

TEST_CASE("ASCII STL: each solid is a surface") {
  auto facets = cube_facets();
  auto data = stl(ascii_stl(facets, "one") + ascii_stl(facets, "two"));
  REQUIRE(data.surfaces.size() == 2);
  CHECK(data.surfaces[0].name == "one");
  CHECK(data.surfaces[1].name == "two");
  for (const auto& s : data.surfaces) {
    CHECK(s.vertices.size() == 8);
    CHECK(closed_and_consistent(s));
  }
}

TEST_CASE("binary STL with an absurd triangle count is refused before allocating") {
  std::string bytes = binary_stl(cube_facets(), "forged", 0xFFFFFFFFu);
  CHECK_THROWS_WITH(stl(bytes), Catch::Contains("announces 4294967295 triangles") &&
                                    Catch::Contains("file has 684 bytes"));
  CHECK_THROWS_WITH(stl("short"), Catch::Contains("c.stl: too short"));
}

TEST_CASE("binary STL with a NaN coordinate is refused") {
  auto facets = cube_facets();
  facets[3][1].y = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(stl(binary_stl(facets, "", 12)), Catch::Contains("c.stl: triangle 4"));
}

TEST_CASE("ASCII STL errors name the line") {
  CHECK_THROWS_WITH(stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
                    "c.stl:6: facet has 2 vertices, expected 3");
  CHECK_THROWS_WITH(stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n"),
                    "c.stl:4: y coordinate 'nan' is not a finite number");
  CHECK_THROWS_WITH(stl("solid x\nfacet normal 0 0 1\n"), Catch::Contains("missing 'endsolid'"));
  CHECK_THROWS_WITH(stl("solid x\nbanana\n"), "c.stl:2: expected 'facet' or 'endsolid'");
}

TEST_CASE("STL triangles collapsed by welding are skipped with a warning") {
  auto facets = cube_facets();
  facets.push_back({Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 1, 1}});
  auto data = stl(binary_stl(facets, "", 13));
  CHECK(data.surfaces[0].triangles.size() == 12);
  REQUIRE(data.warnings.size() == 1);
}
