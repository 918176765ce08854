// The built-in test geometries are what the benchmarks and tests assume:
// a closed box is watertight, its normals point out of it (into the rock),
// and its area and volume are the box's, also at mine coordinates.
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <map>
#include <utility>

namespace adit::bem::test {
namespace {

TEST_CASE("closed box: watertight, normals outward, exact area and volume") {
  const Vec3 offset = GENERATE(Vec3{0, 0, 0}, Vec3{6.0e6, 2.0e6, -1500.0});
  const Vec3 lo = offset + Vec3{1, 2, 3}, hi = offset + Vec3{16, 27, 33};
  const TriangleSurface box = closed_box(lo, hi, 2.0);
  // Every directed edge once, and its reverse once: closed and consistently oriented.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  double area = 0, volume = 0;
  for (const Triangle& t : box.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    // Relative to lo: the divergence theorem without mine-size cancellation.
    const Vec3 a = box.vertices[t[0]] - lo, b = box.vertices[t[1]] - lo,
               c = box.vertices[t[2]] - lo;
    const Vec3 n = cross(b - a, c - a);
    area += 0.5 * norm(n);
    volume += dot(a, cross(b, c)) / 6.0;
  }
  for (const auto& [edge, count] : edges) {
    CHECK(count == 1);
    CHECK(edges.count({edge.second, edge.first}) == 1);
  }
  CHECK(area == Approx(2 * (15.0 * 25 + 15.0 * 30 + 25.0 * 30)).epsilon(1e-9));
  CHECK(volume == Approx(15.0 * 25 * 30).epsilon(1e-9));       // positive: normals outward
  CHECK(box.vertices.size() == 2 + box.triangles.size() / 2);  // Euler: a sphere's topology
}

}  // namespace
}  // namespace adit::bem::test
