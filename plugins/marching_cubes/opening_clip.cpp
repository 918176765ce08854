#include "opening_clip.h"

#include <adit/error.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <exception>
#include <string>

namespace adit::marching_cubes {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
constexpr std::uint32_t kNew = 0xffffffffu;

Point point(const Vec3& p) {
  return {p.x, p.y, p.z};
}
Vec3 vec(const Point& p) {
  return {p.x(), p.y(), p.z()};
}

Mesh wall_mesh(const std::vector<TriangleSurface>& walls) {
  Mesh mesh;
  for (const TriangleSurface& wall : walls) {
    Mesh one;
    std::vector<Mesh::Vertex_index> ids;
    for (const Vec3& p : wall.vertices) ids.push_back(one.add_vertex(point(p)));
    for (const Triangle& t : wall.triangles)
      if (one.add_face(ids[t[0]], ids[t[1]], ids[t[2]]) == Mesh::null_face())
        throw Error("wall '" + wall.name +
                    "': a triangle joins the surface non-manifoldly; isosurfaces cannot be "
                    "clipped by it (clip=false draws them unclipped)");
    if (!CGAL::is_closed(one))
      throw Error("wall '" + wall.name +
                  "' is not a closed surface, so its inside is not defined; isosurfaces "
                  "cannot be clipped by it (clip=false draws them unclipped)");
    mesh.join(one);
  }
  return mesh;
}

// The isosurface as a CGAL mesh, each vertex knowing its index in `mesh`;
// degenerate triangles (marching cubes makes them where a grid value
// equals the iso value) are left out, as corefinement requires.
Mesh surface_mesh(const RenderMesh& mesh,
                  Mesh::Property_map<Mesh::Vertex_index, std::uint32_t>& source) {
  Mesh out;
  source = out.add_property_map<Mesh::Vertex_index, std::uint32_t>("v:source", kNew).first;
  std::vector<Mesh::Vertex_index> ids;
  ids.reserve(mesh.positions.size());
  for (std::size_t n = 0; n < mesh.positions.size(); ++n) {
    ids.push_back(out.add_vertex(point(mesh.positions[n])));
    source[ids.back()] = static_cast<std::uint32_t>(n);
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a == b || b == c || a == c) continue;
    if (CGAL::collinear(out.point(ids[a]), out.point(ids[b]), out.point(ids[c]))) continue;
    out.add_face(ids[a], ids[b], ids[c]);  // a non-manifold face is left out too
  }
  out.collect_garbage();
  return out;
}

Point centroid(const Mesh& m, Mesh::Face_index f) {
  const auto h = m.halfedge(f);
  return CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
}

// Whole triangles with no vertex in an opening: the fallback when the
// surface cannot be corefined.
ClipStats drop_touching(RenderMesh& mesh, const CGAL::Side_of_triangle_mesh<Mesh, K>& side) {
  ClipStats stats;
  stats.exact = false;
  std::vector<char> inside(mesh.positions.size());
  for (std::size_t n = 0; n < mesh.positions.size(); ++n)
    inside[n] = side(point(mesh.positions[n])) == CGAL::ON_BOUNDED_SIDE;
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    if (inside[mesh.indices[t]] || inside[mesh.indices[t + 1]] || inside[mesh.indices[t + 2]]) {
      ++stats.removed_faces;
      continue;
    }
    kept.insert(kept.end(), mesh.indices.begin() + t, mesh.indices.begin() + t + 3);
  }
  mesh.indices = std::move(kept);
  return stats;
}

}  // namespace

ClipStats clip_to_rock(RenderMesh& mesh, const std::vector<TriangleSurface>& walls) {
  ClipStats stats;
  if (walls.empty() || mesh.indices.empty()) return stats;
  Mesh rock_walls = wall_mesh(walls);
  if (rock_walls.is_empty()) return stats;
  const CGAL::Side_of_triangle_mesh<Mesh, K> side(rock_walls);

  Mesh::Property_map<Mesh::Vertex_index, std::uint32_t> source;
  Mesh surface = surface_mesh(mesh, source);
  const Mesh original = surface;  // for the triangle each new vertex splits
  try {
    namespace params = CGAL::parameters;
    CGAL::Polygon_mesh_processing::corefine(surface, rock_walls, params::default_values(),
                                            params::do_not_modify(true));
  } catch (const std::exception&) {
    return drop_touching(mesh, side);
  }

  const Tree tree(faces(original).first, faces(original).second, original);
  const auto original_source =
      original.property_map<Mesh::Vertex_index, std::uint32_t>("v:source").first;
  RenderMesh out;
  out.opacity = mesh.opacity;
  const bool has_normals = mesh.normals.size() == mesh.positions.size();
  const bool has_scalars = mesh.scalars.size() == mesh.positions.size();
  std::vector<std::uint32_t> index(
      surface.number_of_vertices() + surface.number_of_removed_vertices(), kNew);
  auto add_vertex = [&](Mesh::Vertex_index v) {
    std::uint32_t& at = index[v.idx()];
    if (at != kNew) return at;
    at = static_cast<std::uint32_t>(out.positions.size());
    const Point p = surface.point(v);
    out.positions.push_back(vec(p));
    Vec3 normal;
    float scalar = 0;
    if (source[v] != kNew) {
      if (has_normals) normal = mesh.normals[source[v]];
      if (has_scalars) scalar = mesh.scalars[source[v]];
    } else {
      // A vertex corefinement made: interpolated in the triangle it lies on.
      const auto [q, f] = tree.closest_point_and_primitive(p);
      const auto h = original.halfedge(f);
      const std::uint32_t c[3] = {original_source[original.source(h)],
                                  original_source[original.target(h)],
                                  original_source[original.target(original.next(h))]};
      const Vec3 a = mesh.positions[c[0]], b = mesh.positions[c[1]], d = mesh.positions[c[2]];
      const Vec3 n = cross(b - a, d - a);
      const double area = dot(n, n);
      double w[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
      if (area > 0) {
        const Vec3 x = vec(q);
        w[0] = dot(cross(b - x, d - x), n) / area;
        w[1] = dot(cross(d - x, a - x), n) / area;
        w[2] = 1 - w[0] - w[1];
      }
      for (int k = 0; k < 3; ++k) {
        if (has_normals) normal = normal + w[k] * mesh.normals[c[k]];
        if (has_scalars) scalar += static_cast<float>(w[k]) * mesh.scalars[c[k]];
      }
      normal = normalized(normal);
    }
    if (has_normals) out.normals.push_back(normal);
    if (has_scalars) out.scalars.push_back(scalar);
    return at;
  };
  for (Mesh::Face_index f : surface.faces()) {
    if (side(centroid(surface, f)) == CGAL::ON_BOUNDED_SIDE) {
      ++stats.removed_faces;
      continue;
    }
    for (Mesh::Vertex_index v : vertices_around_face(surface.halfedge(f), surface))
      out.indices.push_back(add_vertex(v));
  }
  mesh = std::move(out);
  return stats;
}

}  // namespace adit::marching_cubes
