#include "isosurface.h"

#include "mesh_checks.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

using namespace adit;
using adit::marching_cubes::ScalarVolume;
using adit::marching_cubes::extract_isosurface;

namespace {

struct SampledVolume {
  std::vector<double> values;
  ScalarVolume volume;
};

SampledVolume sample(int n, Vec3 origin, double h, const std::function<double(Vec3)>& f) {
  SampledVolume s;
  s.values.resize(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        s.values[i + n * (j + static_cast<std::size_t>(n) * k)] = f({origin.x + i * h, origin.y + j * h, origin.z + k * h});
  s.volume.dims = {n, n, n};
  s.volume.origin = origin;
  s.volume.spacing = {h, h, h};
  s.volume.values = s.values.data();
  return s;
}

bool near_grid_bound(Vec3 p, const ScalarVolume& v, double tol) {
  const double lo[3] = {v.origin.x, v.origin.y, v.origin.z};
  const double h[3] = {v.spacing.x, v.spacing.y, v.spacing.z};
  const double x[3] = {p.x, p.y, p.z};
  for (int a = 0; a < 3; ++a)
    if (std::abs(x[a] - lo[a]) < tol || std::abs(x[a] - (lo[a] + (v.dims[a] - 1) * h[a])) < tol) return true;
  return false;
}

void check_sphere(Vec3 origin) {
  // Radius 10 cells: the chordal triangles of a linearly interpolated
  // distance field then lose about 0.3% of the area, inside the 1% bound.
  const double h = 1.0, r = 10.0;
  const Vec3 c = origin + Vec3{12.3, 12.6, 12.1};
  const auto s = sample(26, origin, h, [&](Vec3 p) {
    const Vec3 d = p - c;
    return std::sqrt(dot(d, d)) - r;
  });
  SilentProgress progress;
  const RenderMesh m = extract_isosurface(s.volume, 0.0, progress);
  REQUIRE(m.indices.size() > 300);
  REQUIRE(m.normals.size() == m.positions.size());

  // Closed and consistently oriented: every edge used once each way.
  for (const auto& [edge, use] : test::edge_uses(m)) {
    INFO("edge " << edge.first << "-" << edge.second);
    REQUIRE(use.forward == 1);
    REQUIRE(use.backward == 1);
  }
  const double area = test::surface_area(m);
  CHECK(std::abs(area - 4 * M_PI * r * r) / (4 * M_PI * r * r) < 0.01);
  // Outward facing: volume positive and close to the ball's (same 1% logic).
  const double volume = test::signed_volume(m, c);
  CHECK(std::abs(volume - 4.0 / 3.0 * M_PI * r * r * r) / (4.0 / 3.0 * M_PI * r * r * r) < 0.01);
  // Vertices on the sphere: error of linear interpolation of |x| - r across
  // a unit cell is below h^2 / (2 r) = 0.05.
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 d = m.positions[v] - c;
    const double dist = std::sqrt(dot(d, d));
    REQUIRE(std::abs(dist - r) < 0.05);
    // Gradient normals point outwards, along the radius within ~3 degrees.
    REQUIRE(dot(m.normals[v], (1.0 / dist) * d) > 0.998);
  }
}

}  // namespace

TEST_CASE("sphere distance field gives a closed outward surface of the right area", "[marching_cubes]") {
  check_sphere({0, 0, 0});
}

TEST_CASE("sphere far from the origin (mine coordinates) still closed and accurate", "[marching_cubes]") {
  check_sphere({2.5e6, 7.1e6, -1.2e3});
}

TEST_CASE("linear field gives the exact inclined plane", "[marching_cubes]") {
  // f = z + 0.3 x: the surface f = 5 is the plane z = 5 - 0.3 x, which
  // linear interpolation reproduces to rounding.
  const auto s = sample(11, {0, 0, 0}, 1.0, [](Vec3 p) { return p.z + 0.3 * p.x; });
  SilentProgress progress;
  const RenderMesh m = extract_isosurface(s.volume, 5.0, progress);
  REQUIRE(!m.indices.empty());
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    REQUIRE(std::abs(m.positions[v].z + 0.3 * m.positions[v].x - 5.0) < 1e-12);
    const Vec3 expected = {0.3 / std::sqrt(1.09), 0, 1 / std::sqrt(1.09)};
    REQUIRE(dot(m.normals[v], expected) > 1 - 1e-9);
  }
  // The plane crosses the 10 x 10 x 10 box over x, y in [0, 10].
  CHECK(test::surface_area(m) == Approx(100 * std::sqrt(1.09)).epsilon(1e-9));
  // Open edges only on the box sides.
  for (const auto& [edge, use] : test::edge_uses(m)) {
    if (use.forward == 1 && use.backward == 1) continue;
    REQUIRE(use.forward + use.backward == 1);
    REQUIRE(near_grid_bound(m.positions[edge.first], s.volume, 1e-9));
    REQUIRE(near_grid_bound(m.positions[edge.second], s.volume, 1e-9));
  }
}

TEST_CASE("ambiguous faces follow the bilinear saddle (asymptotic decider)", "[marching_cubes]") {
  // One voxel, constant in z, face values 4 (x - 1/2)(y - 1/2) + e: corners
  // (0,0),(1,1) at 1 + e, (1,0),(0,1) at e - 1. For e > 0 the saddle is
  // above 0, the high corners join and the surface cuts off the low
  // corners; for e < 0 it cuts off the high ones.
  for (double e : {0.5, -0.5}) {
    std::vector<double> values(8);
    for (int c = 0; c < 8; ++c) values[c] = 4 * ((c & 1) - 0.5) * (((c >> 1) & 1) - 0.5) + e;
    ScalarVolume vol;
    vol.dims = {2, 2, 2};
    vol.values = values.data();
    SilentProgress progress;
    const RenderMesh m = extract_isosurface(vol, 0.0, progress);
    REQUIRE(m.indices.size() == 4 * 3);  // two quads
    const std::vector<Vec3> cut = e > 0 ? std::vector<Vec3>{{1, 0, 0}, {0, 1, 0}} : std::vector<Vec3>{{0, 0, 0}, {1, 1, 0}};
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      bool near_one = false;
      for (const Vec3& corner : cut) {
        bool all = true;
        for (int n = 0; n < 3; ++n) {
          const Vec3 d = m.positions[m.indices[t + n]] - corner;
          all &= d.x * d.x + d.y * d.y < 0.26 * 0.26;  // crossings sit 0.25 from the cut corner
        }
        near_one |= all;
      }
      INFO("e = " << e << ", triangle " << t / 3);
      REQUIRE(near_one);
    }
  }
}

TEST_CASE("random fields give watertight surfaces open only at the grid bounds", "[marching_cubes]") {
  // Noise makes every ambiguous configuration (faces and interiors) occur;
  // consistent face decisions must still close every interior edge.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  const auto s = sample(14, {0, 0, 0}, 1.0, [&](Vec3) { return noise(rng); });
  SilentProgress progress;
  const RenderMesh m = extract_isosurface(s.volume, 0.0, progress);
  REQUIRE(m.indices.size() > 1000);
  int open = 0;
  for (const auto& [edge, use] : test::edge_uses(m)) {
    if (use.forward == 1 && use.backward == 1) continue;
    REQUIRE(use.forward + use.backward == 1);
    REQUIRE(near_grid_bound(m.positions[edge.first], s.volume, 1e-12));
    REQUIRE(near_grid_bound(m.positions[edge.second], s.volume, 1e-12));
    ++open;
  }
  CHECK(open > 0);
  // Same input, same output.
  const RenderMesh again = extract_isosurface(s.volume, 0.0, progress);
  CHECK(again.indices == m.indices);
}

TEST_CASE("voxels wholly inside an opening are skipped, crossing voxels use extrapolated values", "[marching_cubes]") {
  const int n = 12;
  auto s = sample(n, {0, 0, 0}, 1.0, [](Vec3 p) { return p.x; });
  std::vector<std::uint8_t> mask(s.values.size(), 0);
  // The caller has already replaced opening values (here the exact linear
  // field); points deeper inside carry NaN and must never be touched.
  const Vec3 c{5.5, 5.5, 5.5};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 d = Vec3{double(i), double(j), double(k)} - c;
        const std::size_t at = i + n * (j + static_cast<std::size_t>(n) * k);
        if (dot(d, d) < 3.2 * 3.2) mask[at] = 1;
        if (dot(d, d) < 1.5 * 1.5) s.values[at] = std::nan("");
      }
  s.volume.mask = mask.data();
  SilentProgress progress;
  const RenderMesh m = extract_isosurface(s.volume, 5.5, progress);
  REQUIRE(!m.indices.empty());
  for (const Vec3& p : m.positions) {
    REQUIRE(std::abs(p.x - 5.5) < 1e-12);
    const Vec3 d = p - c;
    REQUIRE(dot(d, d) > 1.5 * 1.5);  // never in voxels with a NaN corner
  }
}
