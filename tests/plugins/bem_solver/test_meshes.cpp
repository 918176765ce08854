#include "test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace adit::bem::test {

namespace {

Vec3 unit(Vec3 v) {
  const double n = std::sqrt(dot(v, v));
  return (1.0 / n) * v;
}

}  // namespace

TriangleSurface icosphere(double radius, int level, Vec3 centre) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : v) p = unit(p);
  std::vector<Triangle> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(unit(v[a] + v[b]));
      const auto index = static_cast<std::uint32_t>(v.size() - 1);
      mid[key] = index;
      return index;
    };
    std::vector<Triangle> next;
    for (const Triangle& tri : f) {
      const std::uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                          c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  TriangleSurface s;
  s.name = "sphere";
  for (const Vec3& p : v) s.vertices.push_back(centre + radius * p);
  s.triangles = std::move(f);
  // The icosahedron above is counter-clockwise seen from outside: its
  // right-hand normals already point out of the opening, into the rock.
  return s;
}

TriangleSurface cylinder(double radius, double z0, double z1, int segments) {
  const double pi = 3.14159265358979323846;
  const double arc = 2.0 * pi * radius / segments;
  const double ring_step = arc * std::sqrt(3.0) / 2.0;
  const int rings = std::max(1, static_cast<int>(std::lround((z1 - z0) / ring_step)));
  TriangleSurface s;
  s.name = "cylinder";
  for (int r = 0; r <= rings; ++r) {
    const double z = z0 + (z1 - z0) * r / rings;
    const double shift = (r % 2) * 0.5;  // staggered rings give near-equilateral triangles
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * pi * (k + shift) / segments;
      s.vertices.push_back({radius * std::cos(a), radius * std::sin(a), z});
    }
  }
  auto id = [&](int r, int k) {
    return static_cast<std::uint32_t>(r * segments + (k % segments + segments) % segments);
  };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      if (r % 2 == 0) {
        s.triangles.push_back({id(r, k), id(r, k + 1), id(r + 1, k)});
        s.triangles.push_back({id(r, k + 1), id(r + 1, k + 1), id(r + 1, k)});
      } else {
        s.triangles.push_back({id(r, k), id(r + 1, k + 1), id(r + 1, k)});
        s.triangles.push_back({id(r, k), id(r, k + 1), id(r + 1, k + 1)});
      }
    }
  // Caps: fans around a centre node (bottom faces -z, top +z into the rock).
  for (int end = 0; end < 2; ++end) {
    const int ring = end == 0 ? 0 : rings;
    s.vertices.push_back({0, 0, end == 0 ? z0 : z1});
    const auto centre = static_cast<std::uint32_t>(s.vertices.size() - 1);
    for (int k = 0; k < segments; ++k)
      s.triangles.push_back(end == 0 ? Triangle{centre, id(ring, k + 1), id(ring, k)}
                                     : Triangle{centre, id(ring, k), id(ring, k + 1)});
  }
  return s;
}

TriangleSurface geodesic_sphere(double radius, int frequency, Vec3 centre) {
  // Class I geodesic subdivision of each icosahedron face into f^2 triangles.
  const TriangleSurface ico = icosphere(1.0, 0);
  TriangleSurface s;
  s.name = "sphere";
  auto key_of = [](Vec3 p) {
    return std::to_string(std::lround(p.x * 1e9)) + "," + std::to_string(std::lround(p.y * 1e9)) +
           "," + std::to_string(std::lround(p.z * 1e9));
  };
  std::map<std::string, std::uint32_t> index;
  auto vertex = [&](Vec3 p) {
    const double n = std::sqrt(dot(p, p));
    p = (1.0 / n) * p;
    const std::string k = key_of(p);
    auto it = index.find(k);
    if (it != index.end()) return it->second;
    s.vertices.push_back(centre + radius * p);
    return index[k] = static_cast<std::uint32_t>(s.vertices.size() - 1);
  };
  for (const Triangle& t : ico.triangles) {
    const Vec3 A = ico.vertices[t[0]], B = ico.vertices[t[1]], C = ico.vertices[t[2]];
    auto point = [&](int i, int j) {  // i along AB, j along AC
      const double f = frequency;
      return (1.0 - (i + j) / f) * A + (i / f) * B + (j / f) * C;
    };
    for (int i = 0; i < frequency; ++i)
      for (int j = 0; i + j < frequency; ++j) {
        s.triangles.push_back(
            {vertex(point(i, j)), vertex(point(i + 1, j)), vertex(point(i, j + 1))});
        if (i + j + 1 < frequency)
          s.triangles.push_back(
              {vertex(point(i + 1, j)), vertex(point(i + 1, j + 1)), vertex(point(i, j + 1))});
      }
  }
  return s;
}

TriangleSurface closed_box(Vec3 lo, Vec3 hi, double spacing) {
  const Vec3 size = hi - lo;
  const int n[3] = {std::max(1, static_cast<int>(std::lround(size.x / spacing))),
                    std::max(1, static_cast<int>(std::lround(size.y / spacing))),
                    std::max(1, static_cast<int>(std::lround(size.z / spacing)))};
  TriangleSurface s;
  s.name = "box";
  // Lattice points on the surface, numbered once each.
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](std::array<int, 3> g) {
    const auto found = index.find(g);
    if (found != index.end()) return found->second;
    s.vertices.push_back(
        {lo.x + size.x * g[0] / n[0], lo.y + size.y * g[1] / n[1], lo.z + size.z * g[2] / n[2]});
    return index[g] = static_cast<std::uint32_t>(s.vertices.size() - 1);
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) is right-handed
    for (int side = 0; side < 2; ++side)
      for (int a = 0; a < n[u]; ++a)
        for (int b = 0; b < n[v]; ++b) {
          auto at = [&](int da, int db) {
            std::array<int, 3> g{};
            g[axis] = side * n[axis];
            g[u] = a + da;
            g[v] = b + db;
            return vertex(g);
          };
          const std::uint32_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          // Counter-clockwise in (u, v) faces +axis: the far side; reversed on the near side.
          if (side == 1) {
            s.triangles.push_back({p00, p10, p11});
            s.triangles.push_back({p00, p11, p01});
          } else {
            s.triangles.push_back({p00, p11, p10});
            s.triangles.push_back({p00, p01, p11});
          }
        }
  }
  return s;
}

std::vector<TriangleSurface> sphere_beside_stope(int frequency) {
  return {geodesic_sphere(5.0, frequency), closed_box({8, -8, -10}, {20, 8, 10}, 2.5)};
}

}  // namespace adit::bem::test
