// Isosurfaces clipped at the walls: nothing inside an opening (classified
// here with CGAL's Side_of_triangle_mesh on the wall itself, not through
// the plugin), while the surface still reaches the wall.
#include "opening_clip.h"
#include "isosurface_visualizer.h"

#include "cylinder_surface.h"

#include <adit/error.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

// The wall as the test's own CGAL mesh: inside test and distance.
struct WallReference {
  explicit WallReference(const TriangleSurface& wall) {
    std::vector<Mesh::Vertex_index> ids;
    for (const Vec3& p : wall.vertices) ids.push_back(mesh.add_vertex({p.x, p.y, p.z}));
    for (const Triangle& t : wall.triangles) mesh.add_face(ids[t[0]], ids[t[1]], ids[t[2]]);
    tree.emplace(faces(mesh).first, faces(mesh).second, mesh);
    side.emplace(mesh);
  }
  bool strictly_inside(const Vec3& p) const {
    return (*side)({p.x, p.y, p.z}) == CGAL::ON_BOUNDED_SIDE;
  }
  double distance(const Vec3& p) const {
    return std::sqrt(tree->squared_distance({p.x, p.y, p.z}));
  }
  Mesh mesh;
  std::optional<Tree> tree;
  std::optional<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

// f = x + 0.5 z on a unit grid over [-10, 10]^3 with the y-axis tunnel
// masked (its stored values garbage, as a solve leaves them), and the wall
// with a stress field as the solve's wall results carry.
VisualInput tunnel_input(const TriangleSurface& wall, double r) {
  VisualInput input;
  Grid3D g;
  g.name = "volume";
  g.dims = {21, 21, 21};
  g.origin = {-10, -10, -10};
  Field f{"value", FieldKind::Scalar, "MPa", {}};
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i) {
        const Vec3 p = g.point(i, j, k);
        const bool inside = std::hypot(p.x, p.z) < r;
        g.mask.push_back(inside);
        f.values.push_back(inside ? 1e6 : p.x + 0.5 * p.z);
      }
  g.fields.set(f);
  input.grids.push_back(g);
  TriangleSurface with_stress = wall;
  with_stress.point_fields.set(
      {"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * wall.vertices.size(), 1.0)});
  input.surfaces.push_back(with_stress);
  return input;
}

double triangle_area(const RenderMesh& m, std::size_t t) {
  return 0.5 * norm(cross(m.positions[m.indices[t + 1]] - m.positions[m.indices[t]],
                          m.positions[m.indices[t + 2]] - m.positions[m.indices[t]]));
}

RenderMesh isosurface(const VisualInput& input, bool clip) {
  adit::marching_cubes::IsosurfaceVisualizer visualizer;
  ParamValues params;
  params.set("field", std::string("value"));
  params.set("values", std::string("0.3"));
  params.set("clip", clip);
  SilentProgress progress;
  return visualizer.build(input, params, progress).triangle_meshes.at(0);
}

}  // namespace

TEST_CASE("isosurface clipped at a tunnel wall: nothing inside, the wall still met",
          "[marching_cubes][clip]") {
  const double r = 3.2;
  const TriangleSurface wall = test::cylinder_surface(r, 40, 30);
  const VisualInput input = tunnel_input(wall, r);
  const WallReference reference(wall);

  const RenderMesh unclipped = isosurface(input, false);
  const RenderMesh clipped = isosurface(input, true);
  auto area_inside = [&](const RenderMesh& m) {
    double inside = 0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Vec3 c = (1.0 / 3) * (m.positions[m.indices[t]] + m.positions[m.indices[t + 1]] +
                                  m.positions[m.indices[t + 2]]);
      if (reference.strictly_inside(c)) inside += triangle_area(m, t);
    }
    return inside;
  };
  auto area = [&](const RenderMesh& m) {
    double sum = 0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) sum += triangle_area(m, t);
    return sum;
  };
  // Today's surface runs through the opening, on the extrapolated values.
  CHECK(area_inside(unclipped) > 10.0);
  // Clipped: no vertex strictly inside, no area inside.
  std::size_t vertices_inside = 0, on_wall = 0;
  for (const Vec3& p : clipped.positions) {
    vertices_inside += reference.strictly_inside(p) && reference.distance(p) > 1e-9;
    on_wall += reference.distance(p) < 1e-9;
  }
  CHECK(vertices_inside == 0);
  CHECK(area_inside(clipped) == 0.0);
  // It still meets the wall: a ring of vertices on it, on both sides of the
  // tunnel, and all the area outside the opening is kept.
  CHECK(on_wall >= 40);
  CHECK(area(clipped) == Approx(area(unclipped) - area_inside(unclipped)).epsilon(0.02));
  // The kept vertices have the surface's normal and value.
  REQUIRE(clipped.normals.size() == clipped.positions.size());
  REQUIRE(clipped.scalars.size() == clipped.positions.size());
  for (std::size_t v = 0; v < clipped.positions.size(); ++v) {
    REQUIRE(clipped.scalars[v] == Approx(0.3f));
    REQUIRE(std::abs(dot(clipped.normals[v], normalized(Vec3{1, 0, 0.5}))) ==
            Approx(1.0).margin(0.05));
  }
}

TEST_CASE("isosurface clipping refuses an open wall by name", "[marching_cubes][clip]") {
  TriangleSurface open = test::cylinder_surface(3, 16, 20, 1, {}, "open tube");
  open.triangles.pop_back();
  RenderMesh mesh;
  mesh.positions = {{-5, 0, -5}, {5, 0, -5}, {0, 0, 5}};
  mesh.indices = {0, 1, 2};
  CHECK_THROWS_WITH(marching_cubes::clip_to_rock(mesh, {open}),
                    Catch::Contains("open tube") && Catch::Contains("clip=false"));
}
