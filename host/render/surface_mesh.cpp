#include "render/surface_mesh.h"

#include <adit/error.h>

#include <cmath>

namespace adit::render {
namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

RenderMesh surface_render_mesh(const TriangleSurface& surface, const std::string& scalar_field,
                               double crease_degrees) {
  const std::size_t nv = surface.vertices.size();
  const std::string who = "surface '" + surface.name + "'";
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
    for (std::uint32_t v : surface.triangles[t])
      if (v >= nv)
        throw Error(who + ": triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) +
                    " of " + std::to_string(nv));

  const Field* point_field = nullptr;
  const Field* cell_field = nullptr;
  if (!scalar_field.empty()) {
    point_field = surface.point_fields.find(scalar_field);
    if (!point_field) cell_field = surface.cell_fields.find(scalar_field);
    const Field* f = point_field ? point_field : cell_field;
    if (!f) throw Error(who + " has no field '" + scalar_field + "'");
    const std::size_t expected = point_field ? nv : surface.triangles.size();
    if (f->kind != FieldKind::Scalar || f->size() != expected)
      throw Error(who + ": field '" + scalar_field + "' is not one scalar per " +
                  (point_field ? "vertex" : "triangle"));
  }

  // Area-weighted face normals (the cross product's length is twice the area).
  std::vector<Vec3> face_normal(surface.triangles.size());
  std::vector<std::vector<std::uint32_t>> faces_of_vertex(nv);
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    face_normal[t] = cross(surface.vertices[tri[1]] - surface.vertices[tri[0]],
                           surface.vertices[tri[2]] - surface.vertices[tri[0]]);
    for (std::uint32_t v : tri) faces_of_vertex[v].push_back(static_cast<std::uint32_t>(t));
  }
  const double cos_crease = std::cos(crease_degrees * kPi / 180.0);

  RenderMesh mesh;
  mesh.positions.reserve(surface.triangles.size() * 3);
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const double own_len = norm(face_normal[t]);
    for (std::uint32_t v : surface.triangles[t]) {
      Vec3 sum{0, 0, 0};
      for (std::uint32_t f : faces_of_vertex[v]) {
        const double len = norm(face_normal[f]);
        if (own_len == 0 || len == 0) continue;
        if (dot(face_normal[f], face_normal[t]) >= cos_crease * own_len * len)
          sum = sum + face_normal[f];
      }
      const double len = norm(sum);
      mesh.positions.push_back(surface.vertices[v]);
      mesh.normals.push_back(len > 0 ? (1.0 / len) * sum : Vec3{0, 0, 1});
      if (point_field) mesh.scalars.push_back(static_cast<float>(point_field->values[v]));
      if (cell_field) mesh.scalars.push_back(static_cast<float>(cell_field->values[t]));
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size() - 1));
    }
  }
  return mesh;
}

RenderMesh polyline_render_mesh(const std::vector<Polyline>& polylines) {
  RenderMesh mesh;
  for (const Polyline& line : polylines) {
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.positions.size());
    const std::size_t n = line.points.size();
    mesh.positions.insert(mesh.positions.end(), line.points.begin(), line.points.end());
    for (std::size_t i = 0; i + 1 < n; ++i)
      mesh.indices.insert(mesh.indices.end(), {first + std::uint32_t(i), first + std::uint32_t(i + 1)});
    if (line.closed && n > 2)
      mesh.indices.insert(mesh.indices.end(), {first + std::uint32_t(n - 1), first});
  }
  return mesh;
}

}  // namespace adit::render
