#include "surface_values.h"

#include <adit/viz/scalar_source.h>

#include <adit/error.h>

#include <cmath>

namespace adit::wall_contours {
namespace {

void check_indices(const TriangleSurface& s) {
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    for (auto v : s.triangles[t])
      if (v >= s.vertices.size())
        throw Error("surface '" + s.name + "': triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) +
                    " of " + std::to_string(s.vertices.size()));
}

Vec3 area_normal(const TriangleSurface& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return cross(s.vertices[tri[1]] - s.vertices[tri[0]], s.vertices[tri[2]] - s.vertices[tri[0]]);
}

bool names_field(const FieldSet& fields, const std::string& name) {
  for (const std::string& n : viz::scalar_names(fields))
    if (n == name) return true;
  return false;
}

}  // namespace

std::vector<double> vertex_values(const TriangleSurface& s, const std::string& name, std::string& unit) {
  check_indices(s);
  const std::string where = "surface '" + s.name + "'";
  std::vector<double> values(s.vertices.size(), std::nan(""));
  if (names_field(s.point_fields, name) || !names_field(s.cell_fields, name)) {
    const auto source = viz::ScalarSource::resolve(s.point_fields, name, s.vertices.size(), where);
    for (std::size_t v = 0; v < values.size(); ++v) values[v] = source.at(v);
    unit = source.unit();
    return values;
  }
  const auto source = viz::ScalarSource::resolve(s.cell_fields, name, s.triangles.size(), where);
  unit = source.unit();
  std::vector<double> sum(s.vertices.size(), 0.0), weight(s.vertices.size(), 0.0);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Vec3 n = area_normal(s, t);
    const double area = 0.5 * std::sqrt(dot(n, n));
    const double value = source.at(t);
    for (auto v : s.triangles[t]) {
      sum[v] += area * value;
      weight[v] += area;
    }
  }
  for (std::size_t v = 0; v < values.size(); ++v)
    if (weight[v] > 0) values[v] = sum[v] / weight[v];
  return values;
}

std::vector<Vec3> vertex_normals(const TriangleSurface& s) {
  check_indices(s);
  std::vector<Vec3> normals(s.vertices.size(), Vec3{0, 0, 0});
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Vec3 n = area_normal(s, t);
    for (auto v : s.triangles[t]) normals[v] = normals[v] + n;
  }
  for (Vec3& n : normals) {
    const double length = std::sqrt(dot(n, n));
    if (length > 0) n = (1.0 / length) * n;
  }
  return normals;
}

}  // namespace adit::wall_contours
