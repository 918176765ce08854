// The mesh check every solve passes first (host/meshcheck/solve_gate.h): the
// defects the issue found solving silently are each refused with the surface
// named, and a good mesh passes with at most a shape warning.
#include "meshcheck/solve_gate.h"
#include "meshcheck_test_util.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

using namespace adit;
using namespace adit::core;
using namespace adit::core::test;

namespace {

TriangleSurface named(TriangleSurface s, const std::string& name) {
  s.name = name;
  return s;
}

// The message DefectiveMesh gives for these surfaces, or "" when they pass.
std::string refusal(const std::vector<TriangleSurface>& surfaces) {
  SilentProgress progress;
  try {
    refuse_defective_meshes(surfaces, progress);
  } catch (const DefectiveMesh& e) {
    CHECK_FALSE(e.lines().empty());
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a closed outward sphere and a box are fit to solve") {
  SilentProgress progress;
  CHECK(refuse_defective_meshes({named(asset_surface("icosphere_2.obj"), "sphere"),
                                 named(moved(asset_surface("box.obj"), {10, 0, 0}), "box")},
                                progress)
            .empty());
}

TEST_CASE("a leaky box is refused naming its hole") {
  auto box = named(asset_surface("box.obj"), "leaky box");
  box.triangles.pop_back();
  const std::string message = refusal({box});
  INFO(message);
  CHECK(contains(message, "not fit to solve"));
  CHECK(contains(message, "'leaky box' hole of 3 edges"));
}

TEST_CASE("an open hemisphere is refused") {
  auto sphere = named(asset_surface("icosphere_2.obj"), "hemisphere");
  std::vector<Triangle> upper;
  for (const Triangle& t : sphere.triangles) {
    const double z = (sphere.vertices[t[0]].z + sphere.vertices[t[1]].z + sphere.vertices[t[2]].z) / 3;
    if (z > 0) upper.push_back(t);
  }
  sphere.triangles = upper;
  const std::string message = refusal({sphere});
  INFO(message);
  CHECK(contains(message, "'hemisphere'"));
  CHECK(contains(message, "open boundar"));
}

TEST_CASE("an inside-out sphere is refused as inside-out") {
  auto sphere = named(asset_surface("icosphere_2.obj"), "inverted");
  for (Triangle& t : sphere.triangles) std::swap(t[1], t[2]);
  const std::string message = refusal({sphere});
  INFO(message);
  CHECK(contains(message, "1 inside-out surface"));
  CHECK(contains(message, "'inverted'"));
}

TEST_CASE("one flipped triangle is refused") {
  auto sphere = named(asset_surface("icosphere_2.obj"), "flipped");
  std::swap(sphere.triangles[17][1], sphere.triangles[17][2]);
  const std::string message = refusal({sphere});
  INFO(message);
  CHECK(contains(message, "3 inconsistently oriented edges"));
}

TEST_CASE("two coincident spheres are refused as intersecting") {
  const auto sphere = asset_surface("icosphere_2.obj");
  const std::string message = refusal({named(sphere, "first"), named(sphere, "second")});
  INFO(message);
  CHECK(contains(message, "intersecting triangle pair"));
  CHECK(contains(message, "'first' triangle"));
  CHECK(contains(message, "'second' triangle"));
}

TEST_CASE("a NaN node is refused naming the node") {
  auto sphere = named(asset_surface("icosphere_1.obj"), "nan");
  sphere.vertices[4].y = std::numeric_limits<double>::quiet_NaN();
  const std::string message = refusal({sphere});
  INFO(message);
  CHECK(contains(message, "'nan' node 4"));
}

TEST_CASE("stretched triangles are a warning, not a refusal") {
  auto sphere = named(asset_surface("icosphere_2.obj"), "stretched");
  for (Vec3& v : sphere.vertices) v.z *= 8;  // a cigar: long thin triangles, still closed
  SilentProgress progress;
  std::vector<std::string> warnings;
  REQUIRE_NOTHROW(warnings = refuse_defective_meshes({sphere}, progress));
  REQUIRE(warnings.size() == 1);
  CHECK(contains(warnings[0], "aspect ratio over 3"));
}

TEST_CASE("the gate can be cancelled") {
  struct CancelledProgress : Progress {
    void report(double, const std::string&) override {}
    bool cancelled() const override { return true; }
  } progress;
  CHECK_THROWS_AS(refuse_defective_meshes({asset_surface("icosphere_3.obj")}, progress), Cancelled);
}
