// Visual layers (spec parsing, the sweep range, the builder with the real
// adit.visualizer.wall_contours plugin) and picking, without any OpenGL.
#include "render/picking.h"
#include "render/shapes.h"
#include "render/visual_layers.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace adit;
using namespace adit::render;

namespace {

Grid3D lattice(Vec3 origin, std::array<int, 3> dims) {
  Grid3D grid;
  grid.name = "box";
  grid.origin = origin;
  grid.spacing = {1, 1, 1};
  grid.dims = dims;
  return grid;
}

// A sphere far from the origin (mine coordinates) with height as a field.
TriangleSurface sphere_with_height(Vec3 centre, double radius) {
  TriangleSurface sphere = uv_sphere(centre, radius, 32, 64);
  sphere.name = "wall";
  Field height{"sigma1", FieldKind::Scalar, "MPa", {}};
  Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
  for (Vec3 v : sphere.vertices) {
    height.values.push_back(v.z - centre.z);
    for (int c = 0; c < 6; ++c) stress.values.push_back(c + 0.5 * (v.z - centre.z));
  }
  sphere.point_fields.set(height);
  sphere.point_fields.set(stress);
  return sphere;
}

}  // namespace

TEST_CASE("layer specs: plugin, assignments, commas inside a value", "[render][layers]") {
  const LayerSpec spec = parse_layer_spec("adit.visualizer.cutting_plane:positions=0,10,20,field=sigma3");
  CHECK(spec.plugin == "adit.visualizer.cutting_plane");
  REQUIRE(spec.assignments.size() == 2);
  CHECK(spec.assignments[0] == "positions=0,10,20");
  CHECK(spec.assignments[1] == "field=sigma3");
  CHECK(parse_layer_spec("adit.visualizer.isosurface").assignments.empty());
  CHECK_THROWS_AS(parse_layer_spec(":field=sigma1"), Error);
  CHECK_THROWS_AS(parse_layer_spec("adit.visualizer.isosurface:oops"), Error);
}

TEST_CASE("the sweep range spans the grid along the plane normal", "[render][layers]") {
  core::Document document;
  core::DatasetData results;
  results.grids.push_back(lattice({10, 20, 30}, {3, 5, 7}));  // 2 x 4 x 6 m
  document.add("results", results);
  ParamValues params;
  params.set("orientation", std::string("plan"));
  auto range = plane_sweep_range(document, params);
  REQUIRE(range);
  CHECK(range->first == Approx(30));
  CHECK(range->second == Approx(36));
  params.set("orientation", std::string("north-south"));  // normal east: x
  range = plane_sweep_range(document, params);
  REQUIRE(range);
  CHECK(range->first == Approx(10));
  CHECK(range->second == Approx(12));
  // Along (1, 1, 0) / sqrt 2: corners (10, 20) and (12, 24).
  params.set("orientation", std::string("normal"));
  params.set("normal_x", 1.0);
  params.set("normal_y", 1.0);
  params.set("normal_z", 0.0);
  range = plane_sweep_range(document, params);
  REQUIRE(range);
  CHECK(range->first == Approx(30 / std::sqrt(2.0)));
  CHECK(range->second == Approx(36 / std::sqrt(2.0)));
  params.set("normal_x", 0.0);
  params.set("normal_y", 0.0);
  CHECK_FALSE(plane_sweep_range(document, params));  // zero normal: no plane
  params.set("grid", std::string("elsewhere"));
  params.set("orientation", std::string("plan"));
  CHECK_FALSE(plane_sweep_range(document, params));
}

TEST_CASE("a ray through the picture centre hits the sphere facing the camera", "[render][picking]") {
  const Vec3 centre{5.0e5, 7.0e6, 300.0};  // double precision matters here
  const double radius = 10.0;
  Scene scene;
  scene.add_surface(sphere_with_height(centre, radius), "sigma1");
  scene.layers.back().style.scalars = {ColourMapId::Viridis, -10, 10, 0};
  scene.colour_bars = {ColourBar{scene.layers.back().style.scalars, "sigma1", "MPa"}};
  Camera camera;
  camera.set_view(ViewPreset::Iso);
  Bounds bounds;
  bounds.add(glm::vec3(-float(radius)));
  bounds.add(glm::vec3(float(radius)));
  camera.fit(bounds, 1.5f);  // scene coordinates: the sphere centre is the origin
  const Ray ray = pick_ray(camera, centre, 0.0f, 0.0f, 1.5f);
  const auto hit = pick(scene, ray);
  REQUIRE(hit);
  // The facets lie inside the true sphere by at most the sagitta of a
  // 64-segment circle, r (1 - cos(pi / 32)) = 0.048 m.
  const Vec3 d = hit->position - centre;
  CHECK(norm(d) == Approx(radius).margin(0.05));
  const Vec3 eye_offset = ray.origin - centre;
  CHECK(hit->distance == Approx(norm(eye_offset) - radius).margin(0.05));
  // The field is linear (height), so interpolation on a facet is exact up
  // to float rounding of the stored scalars.
  REQUIRE(hit->scalar);
  CHECK(*hit->scalar == Approx(d.z).margin(1e-3));
  CHECK(hit->scalar_name == "sigma1");
  // A ray pointing away misses.
  CHECK_FALSE(pick(scene, Ray{ray.origin, -1.0 * ray.direction}));
}

// Orthographic (plan) picking: parallel rays along the view, each through
// the point the pixel shows; off-centre pixels hit the sphere where x, y
// match the pixel's place, even for a sphere partly behind the eye.
TEST_CASE("orthographic pick rays are parallel and hit what the pixel shows", "[render][picking]") {
  const Vec3 centre{5.0e5, 7.0e6, 300.0};
  const double radius = 10.0;
  Scene scene;
  scene.add_surface(sphere_with_height(centre, radius), "sigma1");
  Camera camera;
  camera.set_view(ViewPreset::Plan);
  REQUIRE(camera.orthographic());
  Bounds bounds;
  bounds.add(glm::vec3(-float(radius)));
  bounds.add(glm::vec3(float(radius)));
  camera.fit(bounds, 1.0f);
  camera.zoom(100.0f);  // the eye now sits inside the sphere: ortho still sees it
  const float h = camera.half_height();
  for (float ndc_x : {0.0f, 0.3f, -0.5f})
    for (float ndc_y : {0.0f, 0.4f}) {
      const Ray ray = pick_ray(camera, centre, ndc_x, ndc_y, 1.0f);
      CHECK(ray.direction.z == Approx(-1.0).margin(1e-6));  // straight down
      const double x = ndc_x * h, y = ndc_y * h;
      if (x * x + y * y >= radius * radius * 0.9) continue;
      const auto hit = pick(scene, ray);
      REQUIRE(hit);
      const Vec3 d = hit->position - centre;
      CHECK(d.x == Approx(x).margin(1e-3));
      CHECK(d.y == Approx(y).margin(1e-3));
      CHECK(d.z > 0);  // the top of the sphere, facing the camera
    }
}

TEST_CASE("a point behind a surface is hidden, one on it or in front is not", "[render][picking]") {
  const Vec3 centre{5.0e5, 7.0e6, 300.0};
  Scene scene;
  const TriangleSurface sphere = sphere_with_height(centre, 10.0);
  scene.add_surface(sphere, "sigma1");
  const Vec3 eye = centre + Vec3{0, -50, 0};
  const double tolerance = 1e-6 * 50;
  CHECK(point_hidden(scene, eye, centre + Vec3{0, 15, 0}, tolerance));    // behind the sphere
  CHECK(point_hidden(scene, eye, centre, tolerance));                     // inside it
  CHECK_FALSE(point_hidden(scene, eye, centre + Vec3{0, -12, 0}, tolerance));  // in front
  CHECK_FALSE(point_hidden(scene, eye, centre + Vec3{20, 15, 0}, tolerance));  // beside it
  // Its own vertices on the near side (a contour on the wall it made) show.
  int near_side = 0;
  for (const Vec3& v : sphere.vertices)
    if (v.y < centre.y - 9.0) {
      ++near_side;
      CHECK_FALSE(point_hidden(scene, eye, v, tolerance));
    }
  CHECK(near_side > 10);
  CHECK(opaque_triangle_count(scene) == sphere.triangles.size());
  // A transparent or hidden layer hides nothing.
  scene.layers.back().style.opacity = 0.4f;
  CHECK(opaque_triangle_count(scene) == 0);
  CHECK_FALSE(point_hidden(scene, eye, centre + Vec3{0, 15, 0}, tolerance));
  scene.layers.back().style.opacity = 1.0f;
  scene.layers.back().visible = false;
  CHECK_FALSE(point_hidden(scene, eye, centre + Vec3{0, 15, 0}, tolerance));
}

TEST_CASE("values at the nearest vertex list scalars and tensor components", "[render][picking]") {
  core::Document document;
  core::DatasetData results;
  results.surfaces.push_back(sphere_with_height({0, 0, 0}, 10.0));
  document.add("results", results);
  const auto values = values_near(document, {0.0, 0.0, 10.5});  // just above the north pole
  REQUIRE(values);
  CHECK(values->distance == Approx(0.5).margin(1e-9));
  CHECK(values->vertex_position.z == Approx(10.0));
  std::map<std::string, double> by_name(values->values.begin(), values->values.end());
  CHECK(by_name.at("sigma1") == Approx(10.0));
  CHECK(by_name.at("stress.xx") == Approx(0 + 5.0));
  CHECK(by_name.at("stress.zx") == Approx(5 + 5.0));
}

TEST_CASE("adit.visualizer.wall_contours layers build through the plugin and follow their parameters", "[render][layers]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  REQUIRE(registry.find("adit.visualizer.wall_contours"));  // built with the tests (add_dependencies)
  core::Document document;
  const core::EntityId layer_id =
      document.add("walls", layer_data(registry, parse_layer_spec("adit.visualizer.wall_contours:field=sigma1,count=5")));
  CHECK(layers_draw_walls(document));
  VisualLayerBuilder builder(registry);
  std::vector<std::string> errors;
  // Before any results: nothing drawn, nothing reported.
  Scene scene = scene_with_layers(document, builder, {}, errors);
  CHECK(scene.empty());
  CHECK(errors.empty());

  core::DatasetData results;
  results.surfaces.push_back(sphere_with_height({0, 0, 0}, 10.0));
  const core::EntityId data_id = document.add("results", results);
  builder.inputs_changed();
  scene = scene_with_layers(document, builder, {}, errors);
  CHECK(errors.empty());
  REQUIRE(scene.colour_bars.size() == 1);
  CHECK(scene.colour_bars.front().title == "sigma1");
  CHECK(scene.colour_bars.front().mapping.bands == 5);
  // The sphere's poles are at -10 and +10.
  CHECK(scene.colour_bars.front().mapping.min == Approx(-10).margin(1e-4));
  CHECK(scene.colour_bars.front().mapping.max == Approx(10).margin(1e-4));
  for (const SceneLayer& layer : scene.layers) CHECK(layer.name == "walls");  // the raw walls are left out

  // A parameter edit rebuilds that layer.
  core::VisualLayerData edited = std::get<core::VisualLayerData>(document.at(layer_id).data);
  edited.parameters.set("count", 4LL);
  document.set_data(layer_id, edited);
  scene = scene_with_layers(document, builder, {}, errors);
  REQUIRE(scene.colour_bars.size() == 1);
  CHECK(scene.colour_bars.front().mapping.bands == 4);

  // New data with inputs_changed(): the range follows.
  for (double& v : results.surfaces[0].point_fields.find("sigma1")->values) v *= 3.0;
  document.set_data(data_id, results);
  builder.inputs_changed();
  scene = scene_with_layers(document, builder, {}, errors);
  REQUIRE(scene.colour_bars.size() == 1);
  CHECK(scene.colour_bars.front().mapping.max == Approx(30).margin(1e-3));

  // A failing layer reports once and draws nothing.
  document.add("bad", layer_data(registry, parse_layer_spec("adit.visualizer.wall_contours:field=no_such_field")));
  errors.clear();
  scene = scene_with_layers(document, builder, {}, errors);
  CHECK(errors.size() == 1);
  errors.clear();
  scene_with_layers(document, builder, {}, errors);
  CHECK(errors.empty());
}
