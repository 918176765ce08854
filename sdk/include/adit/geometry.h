// Plain geometric data shared by every interface: points, polylines and
// triangle surfaces. Coordinates are model coordinates in metres.
#pragma once

#include <adit/fields.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace adit {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
// The unit vector along a; a zero vector stays zero rather than becoming NaN.
inline Vec3 normalized(Vec3 a) {
  const double length = norm(a);
  return length > 0 ? (1.0 / length) * a : a;
}
inline double distance(Vec3 a, Vec3 b) { return norm(a - b); }

// An open or closed chain of points: a tunnel contour, a path, a section.
struct Polyline {
  std::string name;
  std::string layer;  // DXF layer or user group
  std::vector<Vec3> points;
  bool closed = false;  // closed: last point joins the first (not repeated)
};

using Triangle = std::array<std::uint32_t, 3>;

// A triangulated surface. For an excavation: nodes counter-clockwise seen
// from the rock, so the right-hand normal points from the opening into rock.
//   vertices  #V points
//   triangles #T index triples into vertices
//   point_fields / cell_fields  per-vertex / per-triangle results
struct TriangleSurface {
  std::string name;
  std::string layer;
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  FieldSet point_fields;
  FieldSet cell_fields;
};

}  // namespace adit
