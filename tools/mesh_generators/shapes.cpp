#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace adit::tools {

namespace {

Vec3 scaled_to(Vec3 p, double radius) {
  double length = norm(p);
  return (radius / length) * p;
}

// Node index per exact position, so shared edges share nodes.
struct NodeTable {
  TriangleSurface* surface;
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  std::uint32_t at(Vec3 p) {
    auto [it, inserted] = index.try_emplace({p.x, p.y, p.z}, std::uint32_t(surface->vertices.size()));
    if (inserted) surface->vertices.push_back(p);
    return it->second;
  }
};

}  // namespace

TriangleSurface icosphere(int level, double radius) {
  TriangleSurface s;
  s.name = "icosphere_" + std::to_string(level);
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 corners[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const Vec3& c : corners) s.vertices.push_back(scaled_to(c, radius));
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      std::pair<std::uint32_t, std::uint32_t> key = std::minmax(a, b);
      auto [it, inserted] = midpoint.try_emplace(key, std::uint32_t(s.vertices.size()));
      if (inserted)
        s.vertices.push_back(scaled_to(0.5 * (s.vertices[a] + s.vertices[b]), radius));
      return it->second;
    };
    std::vector<Triangle> refined;
    for (const Triangle& tr : s.triangles) {
      std::uint32_t ab = mid(tr[0], tr[1]), bc = mid(tr[1], tr[2]), ca = mid(tr[2], tr[0]);
      refined.push_back({tr[0], ab, ca});
      refined.push_back({tr[1], bc, ab});
      refined.push_back({tr[2], ca, bc});
      refined.push_back({ab, bc, ca});
    }
    s.triangles = std::move(refined);
  }
  return s;
}

TriangleSurface closed_cylinder(double radius, double length, int segments) {
  TriangleSurface s;
  s.name = "cylinder";
  const double pi = std::acos(-1.0);
  const double step = 2 * pi * radius / segments;
  const int rings = std::max(1, int(std::lround(length / step)));
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k < segments; ++k) {
      double a = 2 * pi * k / segments;
      s.vertices.push_back({radius * std::cos(a), radius * std::sin(a), length * r / rings});
    }
  auto node = [&](int r, int k) { return std::uint32_t(r * segments + (k % segments)); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      // counter-clockwise seen from outside (radially outward normal)
      s.triangles.push_back({node(r, k), node(r, k + 1), node(r + 1, k + 1)});
      s.triangles.push_back({node(r, k), node(r + 1, k + 1), node(r + 1, k)});
    }
  const std::uint32_t bottom = std::uint32_t(s.vertices.size());
  s.vertices.push_back({0, 0, 0});
  const std::uint32_t top = bottom + 1;
  s.vertices.push_back({0, 0, length});
  for (int k = 0; k < segments; ++k) {
    s.triangles.push_back({bottom, node(0, k + 1), node(0, k)});          // normal -z
    s.triangles.push_back({top, node(rings, k), node(rings, k + 1)});    // normal +z
  }
  return s;
}

TriangleSurface box(double sx, double sy, double sz, double cell) {
  TriangleSurface s;
  s.name = "box";
  NodeTable nodes{&s, {}};
  const double size[3] = {sx, sy, sz};
  // For each axis and side: the face lies at axis = 0 or size; (u, v) span
  // the two other axes in the order that makes u x v point outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);
      const int nu = int(std::lround(size[u] / cell)), nv = int(std::lround(size[v] / cell));
      auto point = [&](int i, int j) {
        double c[3];
        c[axis] = side ? size[axis] : 0.0;
        c[u] = size[u] * i / nu;
        c[v] = size[v] * j / nv;
        return nodes.at({c[0], c[1], c[2]});
      };
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          std::uint32_t a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                        d = point(i, j + 1);
          s.triangles.push_back({a, b, c});
          s.triangles.push_back({a, c, d});
        }
    }
  return s;
}

}  // namespace adit::tools
