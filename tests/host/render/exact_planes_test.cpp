// The powerhouse example solved through the plugins, then a cutting plane
// and an isosurface checked against the walls (issue 12, section 4):
// - plane-wall agreement: sigma1 on the plane where it meets the wall
//   against the wall's own sigma1 interpolated at the same points, for the
//   exact plane (evaluated with the solution) and for today's grid plane;
// - the sigma1 = 20 MPa isosurface: nothing inside an opening, still
//   meeting the walls.
// The walls are classified and measured with CGAL (AABB tree,
// Side_of_triangle_mesh) here, independently of the plugins' code.
#include "render/document_loading.h"
#include "render/visual_layers.h"

#include "core/analysis/analysis_pipeline.h"
#include "core/analysis/document_analysis.h"
#include "core/plugins/plugin_registry.h"

#include <adit/visualizer.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

using namespace adit;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(Vec3 p) {
  return {p.x, p.y, p.z};
}
Vec3 vec(const K::Point_3& p) {
  return {p.x(), p.y(), p.z()};
}

// The walls with their sigma1 point field, for distances, sides and values.
struct Walls {
  explicit Walls(const std::vector<TriangleSurface>& surfaces) {
    for (const TriangleSurface& s : surfaces) {
      const Field* sigma1 = s.point_fields.find("sigma1");
      REQUIRE(sigma1);
      std::vector<Mesh::Vertex_index> ids;
      for (std::size_t v = 0; v < s.vertices.size(); ++v) {
        ids.push_back(mesh.add_vertex(point(s.vertices[v])));
        value.push_back(sigma1->values[v]);
      }
      for (const Triangle& t : s.triangles) mesh.add_face(ids[t[0]], ids[t[1]], ids[t[2]]);
    }
    tree.emplace(faces(mesh).first, faces(mesh).second, mesh);
    side.emplace(mesh);
  }
  double distance(Vec3 p) const { return std::sqrt(tree->squared_distance(point(p))); }
  bool strictly_inside(Vec3 p) const { return (*side)(point(p)) == CGAL::ON_BOUNDED_SIDE; }
  // The wall's sigma1 interpolated linearly at its point nearest to p.
  double sigma1_at(Vec3 p) const {
    const auto [q, f] = tree->closest_point_and_primitive(point(p));
    const auto h = mesh.halfedge(f);
    const Mesh::Vertex_index v[3] = {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
    const Vec3 a = vec(mesh.point(v[0])), b = vec(mesh.point(v[1])), c = vec(mesh.point(v[2])),
               x = vec(q);
    const Vec3 n = cross(b - a, c - a);
    const double w0 = dot(cross(b - x, c - x), n) / dot(n, n),
                 w1 = dot(cross(c - x, a - x), n) / dot(n, n);
    return w0 * value[v[0]] + w1 * value[v[1]] + (1 - w0 - w1) * value[v[2]];
  }
  Mesh mesh;
  std::vector<double> value;
  std::optional<Tree> tree;
  std::optional<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

// One solve of the powerhouse for every case here.
struct Solved {
  core::PluginRegistry registry{{ADIT_BUILD_PLUGIN_DIR}};
  core::AnalysisRun run;
  VisualInput input;
  Solved() {
    registry.rescan();
    core::Document document;
    SilentProgress progress;
    render::open_model(std::string(ADIT_SOURCE_DIR) + "/assets/examples/powerhouse.adit", registry,
                       document, progress);
    run =
        core::run_analysis(registry, core::document_analysis_request(document), nullptr, progress);
    input.surfaces = run.results.surfaces;
    input.grids = run.results.grids;
  }
};
const Solved& solved() {
  static const Solved s;
  return s;
}

RenderGeometry build(const std::string& plugin, const ParamValues& params, bool with_solution) {
  const Solved& s = solved();
  const std::shared_ptr<Visualizer> visualizer = s.registry.create<Visualizer>(plugin);
  SilentProgress progress;
  if (!with_solution) return visualizer->build(s.input, params, progress);
  const auto* field = dynamic_cast<const FieldVisualizer*>(visualizer.get());
  REQUIRE(field);  // the host's proxy keeps the interface
  return field->build(s.input, *s.run.solved.solution, params, progress);
}

ParamValues plane(const std::string& evaluation) {
  ParamValues p;
  p.set("field", std::string("sigma1"));
  p.set("grid", std::string("volume"));
  p.set("orientation", std::string("north-south"));
  p.set("positions", std::string("30"));
  p.set("evaluation", evaluation);
  return p;
}

// sigma1 of the plane at p (x = 30): linear in the triangle holding p, else
// (p in the grid plane's hole) the plane's nearest vertex, what a reader
// sees at the edge of the hole.
double plane_value(const RenderMesh& m, Vec3 p) {
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
               c = m.positions[m.indices[t + 2]];
    const double det = (b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z);
    if (det == 0) continue;
    const double w1 = ((p.y - a.y) * (c.z - a.z) - (c.y - a.y) * (p.z - a.z)) / det;
    const double w2 = ((b.y - a.y) * (p.z - a.z) - (p.y - a.y) * (b.z - a.z)) / det;
    const double eps = 1e-9;
    if (w1 >= -eps && w2 >= -eps && w1 + w2 <= 1 + eps)
      return (1 - w1 - w2) * m.scalars[m.indices[t]] + w1 * m.scalars[m.indices[t + 1]] +
             w2 * m.scalars[m.indices[t + 2]];
  }
  std::size_t nearest = 0;
  for (std::size_t v = 1; v < m.positions.size(); ++v)
    if (distance(m.positions[v], p) < distance(m.positions[nearest], p)) nearest = v;
  return m.scalars[nearest];
}

struct Agreement {
  double max = 0, p95 = 0, mean = 0;
};
Agreement agreement(std::vector<double> relative) {
  Agreement a;
  std::sort(relative.begin(), relative.end());
  a.max = relative.back();
  a.p95 = relative[static_cast<std::size_t>(0.95 * (relative.size() - 1))];
  for (double r : relative) a.mean += r / relative.size();
  return a;
}

}  // namespace

TEST_CASE(
    "powerhouse: the exact plane agrees with the wall stresses where they meet, the grid plane "
    "does not",
    "[render][exact_planes]") {
  const Walls walls(solved().input.surfaces);
  const RenderGeometry exact = build("adit.visualizer.cutting_plane", plane("auto"), true);
  const RenderGeometry grid = build("adit.visualizer.cutting_plane", plane("grid"), true);
  REQUIRE(exact.triangle_meshes.size() == 1);
  REQUIRE(grid.triangle_meshes.size() == 1);
  const RenderMesh& e = exact.triangle_meshes[0];
  const RenderMesh& g = grid.triangle_meshes[0];

  // Where the plane meets the walls, found here: the middle and the ends
  // of each wall triangle's cut by x = 30.
  std::vector<Vec3> section;
  for (Mesh::Face_index f : walls.mesh.faces()) {
    std::vector<Vec3> corners;
    for (Mesh::Vertex_index v : vertices_around_face(walls.mesh.halfedge(f), walls.mesh))
      corners.push_back(vec(walls.mesh.point(v)));
    std::vector<Vec3> cut;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = corners[k], b = corners[(k + 1) % 3];
      if ((a.x - 30) * (b.x - 30) < 0) cut.push_back(a + ((30 - a.x) / (b.x - a.x)) * (b - a));
    }
    if (cut.size() == 2)
      for (double t : {0.1, 0.5, 0.9}) section.push_back(cut[0] + t * (cut[1] - cut[0]));
  }
  REQUIRE(section.size() > 50);
  std::vector<double> exact_error, grid_error;
  for (const Vec3& p : section) {
    const double wall = walls.sigma1_at(p);
    exact_error.push_back(std::abs(plane_value(e, p) - wall) / std::abs(wall));
    grid_error.push_back(std::abs(plane_value(g, p) - wall) / std::abs(wall));
  }
  const Agreement a = agreement(exact_error), b = agreement(grid_error);
  std::cout << "powerhouse plane x = 30 meets the walls at " << section.size()
            << " points; |plane - wall| / wall:\n"
            << "  exact plane: max " << 100 * a.max << "%, 95th percentile " << 100 * a.p95
            << "%, mean " << 100 * a.mean << "%\n"
            << "  grid plane:  max " << 100 * b.max << "%, 95th percentile " << 100 * b.p95
            << "%, mean " << 100 * b.mean << "%\n";
  CHECK(a.max <= 0.02);
  CHECK(b.max > 0.02);
  // Both planes are within the grid's box, so the section points checked
  // are the walls' cut inside it; no vertex of the exact plane lies in an opening.
  for (const Vec3& p : e.positions)
    REQUIRE_FALSE((walls.strictly_inside(p) && walls.distance(p) > 1e-7));
}

TEST_CASE("powerhouse: the 20 MPa sigma1 isosurface stops at the walls", "[render][exact_planes]") {
  const Walls walls(solved().input.surfaces);
  ParamValues params;
  params.set("field", std::string("sigma1"));
  params.set("grid", std::string("volume"));
  params.set("values", std::string("20"));
  auto area_inside = [&](const RenderMesh& m, double& total) {
    double inside = 0;
    total = 0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                 c = m.positions[m.indices[t + 2]];
      const double area = 0.5 * norm(cross(b - a, c - a));
      total += area;
      if (walls.strictly_inside((1.0 / 3) * (a + b + c))) inside += area;
    }
    return inside;
  };
  params.set("clip", false);
  double unclipped_total = 0;
  const double unclipped_inside = area_inside(
      build("adit.visualizer.isosurface", params, false).triangle_meshes.at(0), unclipped_total);
  params.set("clip", true);
  const RenderMesh clipped =
      build("adit.visualizer.isosurface", params, false).triangle_meshes.at(0);
  double clipped_total = 0;
  const double clipped_inside = area_inside(clipped, clipped_total);
  std::size_t inside = 0, on_wall = 0;
  for (const Vec3& p : clipped.positions) {
    inside += walls.strictly_inside(p) && walls.distance(p) > 1e-7;
    on_wall += walls.distance(p) < 1e-7;
  }
  std::cout << "powerhouse sigma1 = 20 MPa isosurface: unclipped " << unclipped_total
            << " m^2 with " << unclipped_inside << " m^2 inside openings; clipped " << clipped_total
            << " m^2 with " << clipped_inside << " m^2 inside, " << on_wall
            << " vertices on the walls\n";
  CHECK(unclipped_inside > 0.05 * unclipped_total);  // today's surface runs into the openings
  CHECK(inside == 0);
  CHECK(clipped_inside == 0.0);
  CHECK(on_wall > 20);
  CHECK(clipped_total == Approx(unclipped_total - unclipped_inside).epsilon(0.05));
}

TEST_CASE(
    "layer builder: exact planes with the solution, grid planes while sweeping and without it",
    "[render][exact_planes]") {
  const Solved& s = solved();
  const Walls walls(s.input.surfaces);
  core::Document document;
  document.add(core::kResultsDatasetName, s.run.results);
  const core::EntityId plane = document.add(
      "plane", render::layer_data(
                   s.registry,
                   render::parse_layer_spec("adit.visualizer.cutting_plane:field=sigma1,"
                                            "grid=volume,orientation=north-south,positions=30")));
  // The plane layer's area in the scene: the exact plane's openings are the
  // walls' section, the grid plane's follow the grid's cells.
  auto area = [&](render::VisualLayerBuilder& builder) {
    std::vector<std::string> errors;
    const render::Scene scene = render::scene_with_layers(document, builder, {}, errors);
    REQUIRE(errors.empty());
    double sum = 0;
    for (const render::SceneLayer& layer : scene.layers)
      if (layer.name == "plane")
        for (std::size_t t = 0; t + 2 < layer.mesh.indices.size(); t += 3) {
          const Vec3 a = layer.mesh.positions[layer.mesh.indices[t]],
                     b = layer.mesh.positions[layer.mesh.indices[t + 1]],
                     c = layer.mesh.positions[layer.mesh.indices[t + 2]];
          sum += 0.5 * norm(cross(b - a, c - a));
        }
    return sum;
  };
  render::VisualLayerBuilder without(s.registry), with(s.registry);
  with.set_solution(
      std::shared_ptr<const Solution>(s.run.solved.solution.get(), [](const Solution*) {}));
  const double grid30 = area(without), exact30 = area(with);
  CHECK(std::abs(exact30 - grid30) > 1.0);
  // The slider moves the plane: the builder follows with the grid's plane.
  with.set_sweeping(true);
  core::VisualLayerData moved = std::get<core::VisualLayerData>(document.at(plane).data);
  moved.parameters.set("positions", std::string("31"));
  document.set_data(plane, moved);
  const double grid31 = area(without), swept31 = area(with);
  CHECK(swept31 == Approx(grid31).epsilon(1e-12));
  // Let go: exact again.
  with.set_sweeping(false);
  const double exact31 = area(with);
  CHECK(std::abs(exact31 - grid31) > 1.0);
  std::cout << "plane areas (m^2): x = 30 grid " << grid30 << ", exact " << exact30
            << "; x = 31 grid " << grid31 << ", swept " << swept31 << ", exact " << exact31 << "\n";
}
