#include "boundary_mesh.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::bem {

namespace {

std::string surface_label(const TriangleSurface& s, std::size_t index) {
  return "excavation " + std::to_string(index + 1) + (s.name.empty() ? "" : " ('" + s.name + "')");
}

}  // namespace

BoundaryMesh build_boundary_mesh(const std::vector<TriangleSurface>& surfaces) {
  if (surfaces.empty()) throw Error("the model has no excavation surfaces to solve for");
  BoundaryMesh mesh;
  // Centre of the bounding box of all nodes: a 1e6 m offset then costs no digits.
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const TriangleSurface& s : surfaces)
    for (const Vec3& v : s.vertices) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw Error("excavation '" + s.name + "' has a vertex with a non-finite coordinate");
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  mesh.origin = 0.5 * (lo + hi);

  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const TriangleSurface& s = surfaces[si];
    if (s.triangles.empty() || s.vertices.size() < 4)
      throw Error(surface_label(s, si) + " has no triangles to solve for");
    const auto base = static_cast<std::uint32_t>(mesh.nodes.size());
    mesh.surface_node_offset.push_back(base);
    mesh.surface_element_offset.push_back(static_cast<std::uint32_t>(mesh.elements.size()));
    for (const Vec3& v : s.vertices) mesh.nodes.push_back(v - mesh.origin);
    for (std::size_t ti = 0; ti < s.triangles.size(); ++ti) {
      const Triangle& t = s.triangles[ti];
      for (std::uint32_t k : t)
        if (k >= s.vertices.size())
          throw Error(surface_label(s, si) + ": triangle " + std::to_string(ti + 1) + " refers to vertex " +
                      std::to_string(k + 1) + " of " + std::to_string(s.vertices.size()));
      Element e;
      e.nodes = {base + t[0], base + t[1], base + t[2]};
      e.surface = static_cast<std::uint32_t>(si);
      const Vec3 a = mesh.nodes[e.nodes[0]], b = mesh.nodes[e.nodes[1]], c = mesh.nodes[e.nodes[2]];
      const Vec3 mesh_normal = cross(b - a, c - a);
      const double twice_area = norm(mesh_normal);
      e.size = std::max({norm(b - a), norm(c - b), norm(a - c)});
      if (!(twice_area > 1e-12 * e.size * e.size))
        throw Error(surface_label(s, si) + ": triangle " + std::to_string(ti + 1) +
                    " is degenerate (zero area)");
      e.area = 0.5 * twice_area;
      e.normal = (-1.0 / twice_area) * mesh_normal;
      e.centroid = (1.0 / 3.0) * (a + b + c);
      mesh.max_element_size = std::max(mesh.max_element_size, e.size);
      mesh.elements.push_back(e);
    }
  }
  mesh.node_elements.resize(mesh.nodes.size());
  for (std::uint32_t ei = 0; ei < mesh.elements.size(); ++ei)
    for (std::uint32_t k : mesh.elements[ei].nodes) mesh.node_elements[k].push_back(ei);
  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const std::uint32_t begin = mesh.surface_node_offset[si];
    for (std::uint32_t k = 0; k < surfaces[si].vertices.size(); ++k)
      if (mesh.node_elements[begin + k].empty())
        throw Error(surface_label(surfaces[si], si) + ": vertex " + std::to_string(k + 1) +
                    " belongs to no triangle");
  }
  return mesh;
}

}  // namespace adit::bem
