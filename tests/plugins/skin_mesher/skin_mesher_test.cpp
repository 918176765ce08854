#include "mesh_invariants.h"
#include "skin_mesher.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using adit::skin::SkinMesher;

namespace {

// Square section in the plane x = x0, counter-clockwise seen from +x.
Polyline square(const std::string& name, double x0, double half) {
  return {name, "", {{x0, -half, -half}, {x0, half, -half}, {x0, half, half}, {x0, -half, half}}, true};
}

// Circle in the plane x = x0 of n vertices starting at angle `start`,
// counter-clockwise seen from +x unless `clockwise`.
Polyline circle(const std::string& name, double x0, double radius, int n, double start = 0, bool clockwise = false) {
  Polyline p{name, "", {}, true};
  for (int k = 0; k < n; ++k) {
    const double t = start + (clockwise ? -1 : 1) * 2 * M_PI * k / n;
    p.points.push_back({x0, radius * std::cos(t), radius * std::sin(t)});
  }
  return p;
}

ParamValues size(double h, bool match = false) {
  ParamValues p;
  p.set("element_size", h);
  p.set("match_sections", match);
  return p;
}

// Enclosed volume of an open tube about the x axis (flux of (0, y, z) / 2
// through the lateral triangles; zero through the end planes x = const).
double tube_volume(const TriangleSurface& s) {
  double v = 0;
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    const Vec3 g = (1.0 / 3) * (a + b + c);
    v += dot(Vec3{0, g.y / 2, g.z / 2}, cross(b - a, c - a)) / 2;
  }
  return v;
}

}  // namespace

TEST_CASE("sections far apart get interpolated sections, edges split to the element size", "[skin]") {
  SilentProgress progress;
  const TriangleSurface s = SkinMesher().mesh({square("S1", 0, 2), square("S2", 10, 2)}, size(1.0), progress);
  REQUIRE(test::indices_valid(s));
  // 4 sides of 4 m split into 4 each: rings of 16; 10 m at 1 m: 11 rings.
  CHECK(s.vertices.size() == 16 * 11);
  CHECK(test::area(s) == Approx(160).epsilon(1e-12));
  CHECK(tube_volume(s) == Approx(160).epsilon(1e-12));  // outward
  CHECK(test::max_aspect_ratio(s) <= 3.0);
  CHECK_FALSE(test::has_degenerate_triangle(s));
}

TEST_CASE("a tapering skin has the frustum's volume", "[skin]") {
  SilentProgress progress;
  const TriangleSurface s = SkinMesher().mesh({square("S1", 0, 1), square("S2", 6, 3)}, size(1.0), progress);
  // Linear sides: prismatoid volume L/6 (A0 + 4 Am + A1) = 6/6 (4 + 64 + 36).
  CHECK(tube_volume(s) == Approx(104).epsilon(1e-12));
  CHECK(test::max_aspect_ratio(s) <= 3.0);
}

TEST_CASE("sections reversed end to end still face outward", "[skin]") {
  SilentProgress progress;
  // Stacked along -x; each square runs clockwise seen from -x's side.
  const TriangleSurface s = SkinMesher().mesh({square("S1", 10, 2), square("S2", 0, 2)}, size(1.0), progress);
  CHECK(tube_volume(s) == Approx(160).epsilon(1e-12));
}

TEST_CASE("mismatched sections give a message naming them", "[skin]") {
  SilentProgress progress;
  SkinMesher m;
  CHECK_THROWS_WITH(m.mesh({circle("north", 0, 3, 12), circle("south", 5, 3, 14)}, size(1.0), progress),
                    Catch::Contains("section 1 'north' has 12 vertices") && Catch::Contains("'south' has 14"));
  CHECK_THROWS_WITH(m.mesh({circle("A", 0, 3, 12), circle("B", 5, 3, 12, 0, true)}, size(1.0), progress),
                    Catch::Contains("section 2 'B' runs the opposite way to section 1 'A'"));
}

TEST_CASE("match_sections resamples, turns and aligns a section to its neighbour", "[skin]") {
  SilentProgress progress;
  // The second circle: another count, clockwise, starting 100 degrees on.
  const Polyline a = circle("A", 0, 3, 24), b = circle("B", 6, 3, 17, 100 * M_PI / 180, true);
  const TriangleSurface s = SkinMesher().mesh({a, b}, size(1.0, true), progress);
  REQUIRE(test::indices_valid(s));
  CHECK(tube_volume(s) > 0);  // outward
  // Untwisted: the lateral area is the cylinder's (2 pi r L = 113.1 m^2)
  // less the chord loss of the 24-gon (1.1 %) and the resampled 17-gon;
  // half a twist would make it a hyperboloid of far larger area.
  const double cylinder = 2 * M_PI * 3 * 6;
  CHECK(test::area(s) < 1.005 * cylinder);
  CHECK(test::area(s) > 0.97 * cylinder);
  CHECK(test::max_aspect_ratio(s) <= 3.0);
}

TEST_CASE("skins do not depend on a large offset and are deterministic", "[skin]") {
  SilentProgress progress;
  const Vec3 d{1e6, 3e6, -800};
  const std::vector<Polyline> sections{circle("A", 0, 3, 24), circle("B", 7, 4, 24, 0.2), circle("C", 12, 2.5, 24)};
  std::vector<Polyline> far;
  for (const auto& p : sections) far.push_back(test::shifted(p, d));
  const TriangleSurface one = SkinMesher().mesh(sections, size(1.0), progress);
  const TriangleSurface two = SkinMesher().mesh(sections, size(1.0), progress);
  const TriangleSurface moved = SkinMesher().mesh(far, size(1.0), progress);
  CHECK(one.triangles == two.triangles);
  REQUIRE(moved.triangles == one.triangles);
  for (std::size_t i = 0; i < one.vertices.size(); ++i) CHECK(norm(moved.vertices[i] - d - one.vertices[i]) < 1e-6);
}

TEST_CASE("garbage sections give adit::Error", "[skin]") {
  SilentProgress progress;
  SkinMesher m;
  CHECK_THROWS_AS(m.mesh({circle("A", 0, 3, 12)}, size(1.0), progress), Error);
  Polyline nan = circle("bad", 5, 3, 12);
  nan.points[3].z = std::nan("");
  CHECK_THROWS_WITH(m.mesh({circle("A", 0, 3, 12), nan}, size(1.0), progress), Catch::Contains("'bad'"));
  Polyline open = circle("open", 5, 3, 12);
  open.closed = false;
  CHECK_THROWS_WITH(m.mesh({circle("A", 0, 3, 12), open}, size(1.0), progress), Catch::Contains("'open'"));
  const Polyline flat{"flat", "", {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}}, true};
  CHECK_THROWS_WITH(m.mesh({flat, flat}, size(1.0), progress), Catch::Contains("'flat'"));
  CHECK_THROWS_AS(m.mesh({circle("A", 0, 3, 12), circle("B", 1e5, 3, 12)}, size(1e-3), progress), Error);
}
