// Counts and invariants on real third-party drawings, with the expected
// numbers taken from the file text by an independent pair reader.
#include "dxf_test_util.h"
#include "meshcheck/mesh_check.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <tuple>

using namespace adit;
using namespace adit::dxf;
using namespace adit::dxf::test;

TEST_CASE("LWPOLYLINE-OCS: every polyline, and OCS polylines lie in their elevation plane") {
  const auto rs = records("gdal__LWPOLYLINE-OCS.dxf");
  auto data = read("gdal__LWPOLYLINE-OCS.dxf");
  CHECK(data.polylines.size() == count(rs, "LWPOLYLINE") + count(rs, "POLYLINE"));  // 7 + 6
  // An OCS point (x, y, elevation) has WCS dot(p, N) = elevation whatever
  // the in-plane axes, and its distance from the plane's origin point
  // elevation * N is |(x, y)|: checks the OCS frame independently of the
  // arbitrary-axis construction. Polylines come out in file order.
  std::size_t checked = 0, index = 0;
  for (const Record& r : rs) {
    if (r.type != "LWPOLYLINE" && r.type != "POLYLINE") continue;
    const Polyline& p = data.polylines.at(index++);
    if (r.type != "LWPOLYLINE" || r.real(230, 1) == 1) continue;
    const Vec3 n{r.real(210), r.real(220), r.real(230)};
    const double length = norm(n);
    const double elevation = r.real(38);
    // coordinates of ~3e6 m: 1e-6 relative is far above rounding
    bool in_plane = true;
    for (const Vec3& v : p.points) in_plane = in_plane && std::abs(dot(v, n) / length - elevation) <= 1e-6 * std::abs(elevation);
    CHECK(in_plane);
    const Vec3 foot = (elevation / length) * n;
    const Vec3 d = p.points[0] - foot;
    CHECK(norm(d) == Approx(std::hypot(r.reals(10).at(0), r.reals(20).at(0))).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 6);  // six LWPOLYLINEs carry an extrusion
}

TEST_CASE("POLI-ALL210_12: thirty 2-D polylines in the plane of their extrusion, and a 3DFACE") {
  const auto rs = records("ezdxf__POLI-ALL210_12.dxf");
  auto data = read("ezdxf__POLI-ALL210_12.dxf");
  REQUIRE(data.polylines.size() == count(rs, "POLYLINE"));
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].triangles.size() >= 1);
  std::size_t p = 0;
  for (const Record& r : rs) {
    if (r.type != "POLYLINE") continue;
    const Vec3 n{r.real(210, 0), r.real(220, 0), r.real(230, 1)};
    const double elevation = r.real(30);
    const double length = norm(n);
    bool in_plane = true;
    for (const Vec3& v : data.polylines[p].points) in_plane = in_plane && std::abs(dot(v, n) / length - elevation) < 1e-9;
    CHECK(in_plane);
    ++p;
  }
}

TEST_CASE("Vulcan R12 export: 3-D polylines keep every vertex") {
  const auto rs = records("Kirra2D__clup_s4_226_406.dxf");
  auto data = read("Kirra2D__clup_s4_226_406.dxf");
  // each POLYLINE's VERTEX records, less a closing repeat of the first
  std::vector<std::size_t> expected;
  std::vector<bool> closed;
  std::vector<Vec3> first, last;
  for (const Record& r : rs) {
    if (r.type == "POLYLINE") {
      expected.push_back(0);
      closed.push_back(static_cast<int>(r.real(70)) & 1);
    } else if (r.type == "VERTEX") {
      Vec3 v{r.real(10), r.real(20), r.real(30)};
      if (expected.back() == 0) first.push_back(v);
      if (last.size() < expected.size()) last.push_back(v);
      last.back() = v;
      ++expected.back();
    }
  }
  REQUIRE(expected.size() == 11);
  std::size_t lines = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Polyline& p = data.polylines.at(i);
    const bool repeat = first[i] == last[i];
    CHECK(p.points.size() == expected[i] - (repeat ? 1 : 0));
    CHECK(p.closed == (closed[i] || repeat));
    CHECK(p.layer == "CLUP_S4_226_406-405");
  }
  for (std::size_t i = expected.size(); i < data.polylines.size(); ++i) lines += data.polylines[i].points.size() - 1;
  CHECK(lines == count(rs, "LINE"));  // the two LINEs, as one chain or two
}

TEST_CASE("mine shaft wireframe: 343 3DFACEs become one welded surface on their layer") {
  const auto rs = records("subsurface__shafts_small.dxf");
  std::size_t triangles = 0;
  std::set<std::tuple<double, double, double>> corners;
  for (const Record& r : rs) {
    if (r.type != "3DFACE") continue;
    std::tuple<double, double, double> c[4];
    for (int k = 0; k < 4; ++k) {
      c[k] = {r.real(10 + k), r.real(20 + k), r.real(30 + k)};
      corners.insert(c[k]);
    }
    triangles += c[3] == c[2] ? 1 : 2;
  }
  auto data = read("subsurface__shafts_small.dxf");
  REQUIRE(data.surfaces.size() == 1);
  CHECK(data.surfaces[0].layer == "Baron schakt");
  CHECK(data.surfaces[0].triangles.size() == triangles);
  CHECK(data.surfaces[0].vertices.size() == corners.size());
}

TEST_CASE("polyface mesh (GDAL 3d.dxf) is a closed unit cube") {
  auto data = read("gdal__3d.dxf");
  REQUIRE(data.surfaces.size() == 1);
  const auto& s = data.surfaces[0];
  CHECK(s.vertices.size() == 8);
  CHECK(s.triangles.size() == 12);  // six quads
  // GDAL's file winds its faces inconsistently (face 1 runs 1-2-3-4 seen
  // from inside, face 2 1-2-5-6 from outside), so only closedness is checked.
  auto report = core::check_mesh({s});
  CHECK(report.closed);
  CHECK(report.nonmanifold_edge_count == 0);
}

TEST_CASE("LINE and ARC chains: every LINE appears as one segment of a chain") {
  const auto rs = records("ezdxf__AC1003_LINE_Example.dxf");
  auto data = read("ezdxf__AC1003_LINE_Example.dxf");
  std::size_t found = 0;
  for (const Record& r : rs) {
    if (r.type != "LINE") continue;
    const Vec3 a{r.real(10), r.real(20), r.real(30)}, b{r.real(11), r.real(21), r.real(31)};
    bool seen = false;
    for (const Polyline& p : data.polylines) {
      const std::size_t n = p.points.size(), segments = p.closed ? n : n - 1;
      for (std::size_t i = 0; i < segments && !seen; ++i) {
        const Vec3 u = p.points[i], v = p.points[(i + 1) % n];
        // joints with ARC ends are shared within the join tolerance (1e-9 of
        // the coordinates), so compare to 1e-9
        auto near = [](Vec3 x, Vec3 y) { return norm(x - y) <= 1e-9; };
        seen = (near(u, a) && near(v, b)) || (near(u, b) && near(v, a));
      }
      if (seen) break;
    }
    found += seen;
  }
  CHECK(found == count(rs, "LINE"));
  // 13 lines and 9 arcs in fewer, longer chains
  CHECK(data.polylines.size() < count(rs, "LINE") + count(rs, "ARC"));
}

TEST_CASE("inserts of one block: six placed copies of its closed square") {
  const auto rs = records("gdal__ocs2wcs3.dxf");
  auto data = read("gdal__ocs2wcs3.dxf");
  REQUIRE(data.polylines.size() == count(rs, "INSERT"));
  for (const Polyline& p : data.polylines) {
    CHECK(p.closed);
    CHECK(p.points.size() == 4);
  }
}

TEST_CASE("blocks inserting each other do not recurse forever") {
  auto data = read("gdal__insert-recursive-pair.dxf");
  bool warned = false;
  for (const auto& w : data.warnings) warned = warned || w.find("inserts itself") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("2-D POLYLINE with VERTEX bulges and a zero-length first segment") {
  auto data = read("gdal__polyline_smooth.dxf");
  REQUIRE(data.polylines.size() == 1);
  const Polyline& p = data.polylines[0];
  CHECK(p.closed);
  for (std::size_t i = 0; i + 1 < p.points.size(); ++i) CHECK_FALSE(p.points[i] == p.points[i + 1]);
}
