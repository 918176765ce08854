// Test-only, independent checks of a triangle surface, written without the
// meshers' or the assembly's code: edge counting for closedness and
// orientation, signed volume, Euler characteristic, areas and aspect ratios.
#pragma once

#include <adit/geometry.h>

#include "signed_volume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace adit::test {


// Aspect ratio sqrt(3) L_max^2 / (4 A): 1 for an equilateral triangle, about
// the ratio of longest edge to shortest altitude (times sqrt(3)/2).
inline double aspect_ratio(Vec3 a, Vec3 b, Vec3 c) {
  const double l = std::max({norm(b - a), norm(c - b), norm(a - c)});
  const double area = norm(cross(b - a, c - a)) / 2;
  return area > 0 ? std::sqrt(3.0) * l * l / (4 * area) : INFINITY;
}

inline double max_aspect_ratio(const TriangleSurface& s) {
  double worst = 0;
  for (const auto& t : s.triangles) {
    worst = std::max(worst, aspect_ratio(s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
  }
  return worst;
}

// "x y z / x y z / x y z" of the worst-shaped triangle, for test messages.
inline std::string worst_triangle(const TriangleSurface& s) {
  double worst = -1;
  std::string text;
  for (const auto& t : s.triangles) {
    const double r = aspect_ratio(s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]);
    if (r <= worst) continue;
    worst = r;
    text.clear();
    for (auto i : t) {
      const Vec3 v = s.vertices[i];
      text += std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) + " / ";
    }
  }
  return text;
}

inline double area(const TriangleSurface& s) {
  double total = 0;
  for (const auto& t : s.triangles) {
    total += norm(cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]])) / 2;
  }
  return total;
}

using adit::test::signed_volume;

inline bool indices_valid(const TriangleSurface& s) {
  for (const auto& t : s.triangles) {
    for (auto i : t) {
      if (i >= s.vertices.size()) return false;
    }
  }
  return true;
}

// Every directed edge once and its reverse once: closed, manifold and
// consistently oriented.
inline bool closed_and_oriented(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    auto it = directed.find({e.second, e.first});
    if (it == directed.end() || it->second != 1) return false;
  }
  return !s.triangles.empty();
}

// Edges used by exactly one triangle (the open boundary).
inline std::size_t open_edge_count(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  }
  return static_cast<std::size_t>(std::count_if(uses.begin(), uses.end(), [](auto& e) { return e.second == 1; }));
}

inline long euler_characteristic(const TriangleSurface& s) {
  std::set<std::uint32_t> used;
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) {
      used.insert(t[k]);
      edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    }
  }
  return static_cast<long>(used.size()) - static_cast<long>(edges.size()) + static_cast<long>(s.triangles.size());
}

inline bool has_degenerate_triangle(const TriangleSurface& s, double relative = 1e-12) {
  for (const auto& t : s.triangles) {
    const Vec3 a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    const double l = std::max({norm(b - a), norm(c - b), norm(a - c)});
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || norm(cross(b - a, c - a)) <= relative * l * l) return true;
  }
  return false;
}

inline Vec3 normal_of(const TriangleSurface& s, const Triangle& t) {
  const Vec3 n = cross(s.vertices[t[1]] - s.vertices[t[0]], s.vertices[t[2]] - s.vertices[t[0]]);
  return (1.0 / norm(n)) * n;
}

inline TriangleSurface shifted(TriangleSurface s, Vec3 d) {
  for (Vec3& v : s.vertices) v = v + d;
  return s;
}

inline Polyline shifted(Polyline p, Vec3 d) {
  for (Vec3& v : p.points) v = v + d;
  return p;
}

// Concatenation with nodes closer than `tolerance` merged (test-only welder,
// brute force: test meshes are small).
inline TriangleSurface merged(const std::vector<TriangleSurface>& parts, double tolerance) {
  TriangleSurface out;
  for (const auto& p : parts) {
    std::vector<std::uint32_t> map(p.vertices.size());
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      std::uint32_t found = static_cast<std::uint32_t>(out.vertices.size());
      for (std::uint32_t j = 0; j < out.vertices.size(); ++j) {
        if (norm(out.vertices[j] - p.vertices[i]) <= tolerance) {
          found = j;
          break;
        }
      }
      if (found == out.vertices.size()) out.vertices.push_back(p.vertices[i]);
      map[i] = found;
    }
    for (const auto& t : p.triangles) out.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  }
  return out;
}

}  // namespace adit::test
