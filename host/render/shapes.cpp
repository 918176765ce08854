#include "render/shapes.h"

#include <cmath>

namespace adit::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

void add_ring_quad(RenderMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                   std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

RenderMesh arrow_mesh(int segments) {
  RenderMesh m;
  const double shaft_r = 0.05, head_r = 0.12, head_start = 0.7;
  const double cone_slope = head_r / (1.0 - head_start);  // normal tilt of the cone
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * kPi * i / segments, c = std::cos(a), s = std::sin(a);
    const Vec3 radial{c, s, 0};
    // Shaft: two rings with radial normals.
    m.positions.push_back({shaft_r * c, shaft_r * s, 0});
    m.positions.push_back({shaft_r * c, shaft_r * s, head_start});
    m.normals.push_back(radial);
    m.normals.push_back(radial);
    // Cone: base ring and apex, normals tilted up the slope.
    const double len = std::sqrt(1 + cone_slope * cone_slope);
    const Vec3 cone_n{c / len, s / len, cone_slope / len};
    m.positions.push_back({head_r * c, head_r * s, head_start});
    m.positions.push_back({0, 0, 1});
    m.normals.push_back(cone_n);
    m.normals.push_back(cone_n);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t k = 4 * i, n = 4 * (i + 1);
    add_ring_quad(m, k, n, n + 1, k + 1);
    m.indices.insert(m.indices.end(), {k + 2, n + 2, n + 3});
  }
  // Disc under the cone, facing down.
  const std::uint32_t centre = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back({0, 0, head_start});
  m.normals.push_back({0, 0, -1});
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * kPi * i / segments;
    m.positions.push_back({head_r * std::cos(a), head_r * std::sin(a), head_start});
    m.normals.push_back({0, 0, -1});
  }
  for (int i = 0; i < segments; ++i)
    m.indices.insert(m.indices.end(), {centre, centre + 2 + i, centre + 1 + i});
  return m;
}

TriangleSurface uv_sphere(Vec3 centre, double radius, int rings, int segments) {
  TriangleSurface s;
  s.name = "sphere";
  s.vertices.push_back(centre + Vec3{0, 0, radius});  // north pole
  for (int r = 1; r < rings; ++r) {
    const double polar = kPi * r / rings;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * kPi * k / segments;
      s.vertices.push_back(centre + radius * Vec3{std::sin(polar) * std::cos(a),
                                                  std::sin(polar) * std::sin(a), std::cos(polar)});
    }
  }
  const std::uint32_t south = static_cast<std::uint32_t>(s.vertices.size());
  s.vertices.push_back(centre + Vec3{0, 0, -radius});
  auto ring_vertex = [&](int r, int k) {
    return static_cast<std::uint32_t>(1 + (r - 1) * segments + (k % segments));
  };
  for (int k = 0; k < segments; ++k) s.triangles.push_back({0, ring_vertex(1, k), ring_vertex(1, k + 1)});
  for (int r = 1; r < rings - 1; ++r)
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = ring_vertex(r, k), b = ring_vertex(r + 1, k),
                          c = ring_vertex(r + 1, k + 1), d = ring_vertex(r, k + 1);
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  for (int k = 0; k < segments; ++k)
    s.triangles.push_back({south, ring_vertex(rings - 1, k + 1), ring_vertex(rings - 1, k)});
  return s;
}

TriangleSurface box_surface(Vec3 lo, Vec3 hi) {
  TriangleSurface s;
  s.name = "box";
  for (int i = 0; i < 8; ++i)
    s.vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  // Faces counter-clockwise seen from outside.
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    s.triangles.push_back({f[0], f[1], f[2]});
    s.triangles.push_back({f[0], f[2], f[3]});
  }
  return s;
}

}  // namespace adit::render
