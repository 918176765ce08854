// Extrusions and skins completed by the facer are closed, outward-facing
// surfaces enclosing the analytic volume.
#include "extrusion_mesher.h"
#include "mesh_invariants.h"
#include "quadtree_facer.h"
#include "skin_mesher.h"

#include <adit/meshing/polyline_tools.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

// Rings of a tiled surface: V = m S nodes, T = 2 m (S - 1) triangles.
Polyline end_ring(const TriangleSurface& s, bool last, const std::string& name) {
  const std::size_t m = s.vertices.size() - s.triangles.size() / 2;
  const std::size_t first = last ? s.vertices.size() - m : 0;
  return {name, name, {s.vertices.begin() + first, s.vertices.begin() + first + m}, true};
}

TriangleSurface face(const Polyline& ring, const std::string& rock) {
  SilentProgress progress;
  ParamValues p;
  p.set("rock_direction", rock);
  return facer::QuadtreeFacer().mesh({ring}, p, progress);
}

}  // namespace

TEST_CASE("an extruded prism closed by two end faces", "[facer][closure]") {
  SilentProgress progress;
  for (const Vec3 offset : {Vec3{0, 0, 0}, Vec3{1e6, 1e6, -2e3}}) {
    Polyline contour{"c", "", {}, true};
    for (int k = 0; k < 40; ++k) {
      const double t = 2 * M_PI * k / 40;
      contour.points.push_back(offset + Vec3{3 * std::cos(t), 2 * std::sin(t), 0});
    }
    ParamValues p;
    p.set("element_size", 1.0);
    p.set("distance", 8.0);
    const TriangleSurface tube = extrusion::ExtrusionMesher().mesh({contour}, p, progress);
    const Polyline start = end_ring(tube, false, "start"), end = end_ring(tube, true, "end");
    const TriangleSurface closed =
        test::merged({tube, face(start, "-z"), face(end, "+z")}, 1e-9 * 10);
    CHECK(test::closed_and_oriented(closed));
    CHECK(test::euler_characteristic(closed) == 2);
    CHECK_FALSE(test::has_degenerate_triangle(closed));
    INFO(test::worst_triangle(closed));
    CHECK(test::max_aspect_ratio(closed) <= 3.0);
    // A right prism over the resampled polygon: volume = area x length,
    // exact up to rounding (relative 1e-9 at a 1e6 m offset).
    const double polygon_area = norm(meshing::newell_normal(start.points)) / 2;
    CHECK(test::signed_volume(closed) == Approx(polygon_area * 8).epsilon(1e-9));
  }
}

TEST_CASE("a skin of serial sections closed by two end faces", "[facer][closure]") {
  SilentProgress progress;
  // Sections square to x, widening then narrowing, all counter-clockwise
  // seen from +x.
  std::vector<Polyline> sections;
  const double half_widths[] = {2, 4, 3};
  for (int s = 0; s < 3; ++s) {
    const double w = half_widths[s], x = 6.0 * s;
    sections.push_back({"S" + std::to_string(s + 1), "stope",
                        {{x, -w, -3}, {x, w, -3}, {x, w, 3}, {x, -w, 3}}, true});
  }
  ParamValues p;
  p.set("element_size", 1.0);
  const TriangleSurface skin = skin::SkinMesher().mesh(sections, p, progress);
  const TriangleSurface closed =
      test::merged({skin, face(end_ring(skin, false, "west"), "-x"), face(end_ring(skin, true, "east"), "+x")}, 1e-9);
  CHECK(test::closed_and_oriented(closed));
  CHECK(test::euler_characteristic(closed) == 2);
  INFO(test::worst_triangle(closed));
    CHECK(test::max_aspect_ratio(closed) <= 3.0);
  // Linear interpolation between rectangles: two frusta of prismatoids;
  // volume = L/6 (A0 + 4 Amid + A1) per interval, exact for linear sides.
  auto area = [](double w0, double w1) { return 6.0 * (w0 + w1); };  // 2w x 6 at mean w
  const double v = 6.0 / 6 * (24 + 4 * area(2, 4) + 48) + 6.0 / 6 * (48 + 4 * area(4, 3) + 36);
  CHECK(test::signed_volume(closed) == Approx(v).epsilon(1e-9));
}
