// A closed faceted cylinder (a prism on a regular polygon, with capped
// ends) for tests of what meets an opening's walls: tunnel of radius r
// along the axis through `centre`, n facets, from -half_length to
// +half_length along the axis. The polygon's corners lie on the circle.
#pragma once

#include <adit/geometry.h>

#include <cmath>
#include <string>

namespace adit::test {

// axis: 0 = x, 1 = y, 2 = z.
inline TriangleSurface cylinder_surface(double r, int n, double half_length, int axis = 1,
                                        Vec3 centre = {}, const std::string& name = "tunnel") {
  const double pi = std::acos(-1.0);
  auto place = [&](double along, double a, double b) {
    // (a, b) across the axis, right-handed with it.
    Vec3 p = axis == 0 ? Vec3{along, a, b} : axis == 1 ? Vec3{b, along, a} : Vec3{a, b, along};
    return centre + p;
  };
  TriangleSurface s;
  s.name = name;
  for (int end = 0; end < 2; ++end)
    for (int k = 0; k < n; ++k) {
      const double t = 2 * pi * k / n;
      s.vertices.push_back(
          place(end ? half_length : -half_length, r * std::cos(t), r * std::sin(t)));
    }
  const auto c0 = static_cast<std::uint32_t>(s.vertices.size());
  s.vertices.push_back(place(-half_length, 0, 0));
  s.vertices.push_back(place(half_length, 0, 0));
  const auto un = static_cast<std::uint32_t>(n);
  for (std::uint32_t k = 0; k < un; ++k) {
    const std::uint32_t a = k, b = (k + 1) % un, c = un + k, d = un + (k + 1) % un;
    // Normals point out of the cylinder (into the rock).
    s.triangles.push_back({a, b, d});
    s.triangles.push_back({a, d, c});
    s.triangles.push_back({c0, b, a});
    s.triangles.push_back({c0 + 1, c, d});
  }
  return s;
}

// The area of that regular polygon: what a plane normal to the axis cuts.
inline double regular_polygon_area(double r, int n) {
  const double pi = std::acos(-1.0);
  return 0.5 * n * r * r * std::sin(2 * pi / n);
}

}  // namespace adit::test
