// Mesh-check highlights: the defect edges as lines at the right places, the
// triangles lifted off the surface by the stated amount, the selected defect
// apart in its own layer, a reversed surface's normals drawn inward; all of
// it accepted by the mock engine (indices in range, finite positions).
#include "meshcheck/defect_list.h"
#include "render/check_highlights.h"
#include "render/mock_engine.h"
#include "render/shapes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace adit;
using namespace adit::render;

namespace {


const SceneLayer* layer_named(const std::vector<SceneLayer>& layers, const std::string& name) {
  for (const SceneLayer& l : layers)
    if (l.name == name) return &l;
  return nullptr;
}

// Every layer uploads to the mock engine, which throws on a bad mesh.
void upload_all(const std::vector<SceneLayer>& layers) {
  MockEngine engine;
  for (const SceneLayer& l : layers) {
    if (l.kind == LayerKind::Lines) CHECK(engine.upload_lines(l.mesh));
    if (l.kind == LayerKind::Triangles) CHECK(engine.upload_triangles(l.mesh));
    if (l.kind == LayerKind::Glyphs) CHECK(engine.upload_glyphs(l.glyphs));
  }
}

struct Checked {
  std::vector<TriangleSurface> surfaces;
  core::DefectList defects;
};

Checked checked(std::vector<TriangleSurface> surfaces) {
  Checked c{std::move(surfaces), {}};
  c.defects = core::defect_list(core::check_mesh(c.surfaces), c.surfaces);
  return c;
}

}  // namespace

TEST_CASE("open edges are drawn as lines on the edges, the selected hole apart", "[render][check]") {
  TriangleSurface box = box_surface({0, 0, 0}, {4, 2, 2});
  // Two holes of three open edges each: a top and a bottom triangle gone.
  box.triangles.erase(box.triangles.begin() + 3);
  box.triangles.erase(box.triangles.begin());
  const Checked c = checked({box});
  REQUIRE(c.defects.rows.size() == 2);

  const std::vector<SceneLayer> all = check_highlight_layers(c.defects, c.surfaces, std::nullopt);
  const SceneLayer* edges = layer_named(all, "mesh check edges");
  REQUIRE(edges);
  CHECK(edges->kind == LayerKind::Lines);
  CHECK(edges->style.line_width >= 3.0f);
  // Two segments per edge: lifted off the surface to either side by a
  // thousandth of the model's diagonal (sqrt(4^2 + 2^2 + 2^2)) along the
  // one triangle's normal, here perpendicular to the edge.
  REQUIRE(edges->mesh.indices.size() == 24);
  const double lift = 1e-3 * std::sqrt(24.0);
  for (std::size_t i = 0; i < 6; ++i) {
    REQUIRE(c.defects.rows[i / 3].edges.size() == 3);
    const core::MeshEdge& e = c.defects.rows[i / 3].edges.at(i % 3);
    const Vec3 a = box.vertices[e.a], b = box.vertices[e.b];
    for (std::size_t copy = 0; copy < 2; ++copy) {
      const std::size_t k = 4 * i + 2 * copy;
      const Vec3 p = edges->mesh.positions[edges->mesh.indices[k]], q = edges->mesh.positions[edges->mesh.indices[k + 1]];
      CHECK(distance(p, a) == Approx(lift).epsilon(1e-9));
      CHECK(distance(q, b) == Approx(lift).epsilon(1e-9));
      CHECK(std::fabs(dot(p - a, b - a)) < 1e-12);  // moved off, not along
    }
  }
  CHECK_FALSE(layer_named(all, "mesh check selected edges"));
  upload_all(all);

  const std::vector<SceneLayer> one = check_highlight_layers(c.defects, c.surfaces, std::size_t(1));
  REQUIRE(layer_named(one, "mesh check edges"));
  CHECK(layer_named(one, "mesh check edges")->mesh.indices.size() == 12);
  const SceneLayer* selected = layer_named(one, "mesh check selected edges");
  REQUIRE(selected);
  CHECK(selected->mesh.indices.size() == 12);
  CHECK(selected->style.line_width > layer_named(one, "mesh check edges")->style.line_width);
  CHECK(selected->style.colour != layer_named(one, "mesh check edges")->style.colour);
}

TEST_CASE("intersecting triangles are lifted off their surface on both sides", "[render][check]") {
  const Checked c = checked({box_surface({0, 0, 0}, {4, 4, 4}), box_surface({2, 2, 2}, {6, 6, 6})});
  REQUIRE(!c.defects.rows.empty());
  const std::vector<SceneLayer> layers = check_highlight_layers(c.defects, c.surfaces, std::nullopt);
  const SceneLayer* tris = layer_named(layers, "mesh check triangles");
  REQUIRE(tris);
  // Two triangles per pair, each drawn on both sides.
  CHECK(tris->mesh.indices.size() == 3 * 2 * 2 * c.defects.rows.size());
  // Lift: a thousandth of the model's diagonal (sqrt(3) * 6).
  const double lift = 1e-3 * std::sqrt(3.0) * 6;
  for (std::size_t i = 0; i < c.defects.rows.size(); ++i) {
    const core::MeshTriangleRef& t = c.defects.rows[i].triangles.at(0);
    const TriangleSurface& s = c.surfaces[t.surface];
    const Vec3 p0 = s.vertices[s.triangles[t.triangle][0]];
    const Vec3 n = cross(s.vertices[s.triangles[t.triangle][1]] - p0, s.vertices[s.triangles[t.triangle][2]] - p0);
    const Vec3 unit = (1.0 / norm(n)) * n;
    // The first overlay corner of this defect sits `lift` off the plane.
    const Vec3 corner = tris->mesh.positions[12 * i];
    CHECK(std::fabs(dot(corner - p0, unit)) == Approx(lift).epsilon(1e-9));
  }
  upload_all(layers);
}

TEST_CASE("a selected reversed surface shows its normals pointing inward", "[render][check]") {
  TriangleSurface sphere = uv_sphere({100, 200, 300}, 5.0, 8, 16);
  for (Triangle& t : sphere.triangles) std::swap(t[1], t[2]);
  const Checked c = checked({sphere});
  REQUIRE(c.defects.rows.size() == 1);
  REQUIRE(c.defects.rows[0].whole_surface);
  CHECK(check_highlight_layers(c.defects, c.surfaces, std::nullopt).empty());
  const std::vector<SceneLayer> layers = check_highlight_layers(c.defects, c.surfaces, std::size_t(0));
  const SceneLayer* normals = layer_named(layers, "mesh check selected edges");
  REQUIRE(normals);
  CHECK(normals->mesh.indices.size() / 2 >= sphere.triangles.size() - 2 * 16);  // pole triangles may be slivers
  for (std::size_t i = 0; i + 1 < normals->mesh.indices.size(); i += 2) {
    const Vec3 from = normals->mesh.positions[normals->mesh.indices[i]];
    const Vec3 to = normals->mesh.positions[normals->mesh.indices[i + 1]];
    CHECK(distance(to, {100, 200, 300}) < distance(from, {100, 200, 300}));
  }
  upload_all(layers);
}

TEST_CASE("duplicate nodes show as cubes at the node", "[render][check]") {
  TriangleSurface box = box_surface({0, 0, 0}, {2, 2, 2});
  box.vertices.push_back(box.vertices[7]);
  box.triangles.back()[1] = 8;  // node 8 at node 7's place
  const Checked c = checked({box});
  const auto row = std::find_if(c.defects.rows.begin(), c.defects.rows.end(),
                                [](const core::Defect& d) { return d.kind == core::DefectKind::DuplicateNode; });
  REQUIRE(row != c.defects.rows.end());
  const std::vector<SceneLayer> layers = check_highlight_layers(c.defects, c.surfaces, std::nullopt);
  const SceneLayer* nodes = layer_named(layers, "mesh check nodes");
  REQUIRE(nodes);
  REQUIRE(nodes->glyphs.instances.size() == 2);
  for (const GlyphInstance& g : nodes->glyphs.instances) CHECK(distance(g.origin, {2, 2, 2}) < 1e-12);
  upload_all(layers);
}
