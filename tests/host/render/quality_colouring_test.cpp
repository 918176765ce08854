// Colour by quality: per-triangle values against triangles of known shape,
// the limit on a band boundary (blue below, red above for aspect ratio),
// and the document scene's option.
#include "core/document/document.h"
#include "meshcheck/triangle_shape.h"
#include "render/colour_map.h"
#include "render/document_scene.h"
#include "render/quality_colouring.h"
#include "render/shapes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::render;

namespace {

// Triangle 0 equilateral (aspect 1, 60 deg), triangle 1 half a 3 x 1
// rectangle (aspect sqrt(3) 10 / 6 = 2.89, 18.4 deg), triangle 2 a 10 x 1
// right triangle (aspect sqrt(3) 101 / 20 = 8.75, 5.7 deg).
TriangleSurface three_shapes() {
  TriangleSurface s;
  s.name = "shapes";
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0},
                {0, 2, 0}, {3, 2, 0}, {3, 3, 0},
                {0, 5, 0}, {10, 5, 0}, {0, 6, 0}};
  s.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  return s;
}

// Where t falls in a banded mapping: the band index as a real number.
double band_position(const ScalarMapping& m, double value) {
  return (value - m.min) / (m.max - m.min) * m.bands;
}

}  // namespace

TEST_CASE("triangle quality values per triangle", "[render][quality]") {
  const TriangleSurface s = three_shapes();
  const std::vector<float> aspect = triangle_quality(s, QualityMeasure::AspectRatio);
  REQUIRE(aspect.size() == 3);
  CHECK(aspect[0] == Approx(1.0).epsilon(1e-6));
  CHECK(aspect[1] == Approx(std::sqrt(3.0) * 10 / 6).epsilon(1e-6));
  CHECK(aspect[2] == Approx(std::sqrt(3.0) * 101 / 20).epsilon(1e-6));
  const std::vector<float> angle = triangle_quality(s, QualityMeasure::MinAngle);
  CHECK(angle[0] == Approx(60.0).epsilon(1e-6));
  CHECK(angle[1] == Approx(std::atan(1.0 / 3.0) * 180 / 3.14159265358979).epsilon(1e-6));
  CHECK(angle[2] == Approx(std::atan(0.1) * 180 / 3.14159265358979).epsilon(1e-6));

  // A degenerate triangle and a bad index get the worst end of the range.
  TriangleSurface broken = s;
  broken.triangles = {{0, 0, 1}, {0, 1, 99}};
  const ScalarMapping m = quality_mapping(QualityMeasure::AspectRatio);
  for (float v : triangle_quality(broken, QualityMeasure::AspectRatio)) CHECK(v == m.max);
  for (float v : triangle_quality(broken, QualityMeasure::MinAngle)) CHECK(v == 0.0f);
}

TEST_CASE("the limit is a band boundary, and red means over the aspect-ratio limit", "[render][quality]") {
  for (double limit : {2.0, 3.0, 4.5}) {
    const ScalarMapping m = quality_mapping(QualityMeasure::AspectRatio, limit);
    CHECK(m.min == 1.0f);
    const double at = band_position(m, limit);
    CHECK(at == Approx(std::round(at)).margin(1e-5));
    // Coolwarm: the band just under the limit is blue, the one over it red.
    const ColourMap& map = colour_map(m.map);
    const glm::vec3 under = map.at(float((std::round(at) - 0.5) / m.bands));
    const glm::vec3 over = map.at(float((std::round(at) + 0.5) / m.bands));
    CHECK(under.b > under.r);
    CHECK(over.r > over.b);

    const ScalarMapping a = quality_mapping(QualityMeasure::MinAngle, limit);
    CHECK(a.min == 0.0f);
    // The first band ends at the limit angle; the range covers 60 degrees.
    CHECK(band_position(a, adit::core::min_angle_for_aspect_limit(limit)) == Approx(1.0).epsilon(1e-5));
    CHECK(a.max >= 60.0f);
  }
  CHECK(quality_colour_bar(QualityMeasure::AspectRatio).title == "aspect ratio (limit 3)");
  CHECK(quality_colour_bar(QualityMeasure::MinAngle).title == "min angle (limit 16.8 deg)");
}

TEST_CASE("a quality surface colours each triangle flat", "[render][quality]") {
  Scene scene;
  TriangleSurface s = three_shapes();
  s.triangles.push_back({0, 1, 42});  // out of range: left out, no error
  const SceneLayer& layer = add_quality_surface(scene, s, QualityMeasure::AspectRatio);
  REQUIRE(layer.mesh.indices.size() == 9);
  REQUIRE(layer.mesh.scalars.size() == 9);
  const std::vector<float> values = triangle_quality(three_shapes(), QualityMeasure::AspectRatio);
  for (std::size_t t = 0; t < 3; ++t)
    for (int k = 0; k < 3; ++k) CHECK(layer.mesh.scalars[3 * t + k] == values[t]);
  CHECK(layer.style.use_scalars);
  CHECK(layer.style.scalars.bands == 8);
}

TEST_CASE("the document scene colours excavations by quality on request", "[render][quality]") {
  core::Document document;
  core::ExcavationData excavation;
  excavation.mesh = box_surface({0, 0, 0}, {10, 1, 1});  // long faces: aspect 4.5 or so
  document.add("drift", excavation);
  // Results walls exist: normally the excavation mesh is left out.
  core::DatasetData results;
  TriangleSurface wall = box_surface({0, 0, 0}, {10, 1, 1});
  wall.point_fields.set(Field{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(8, 1.0)});
  results.surfaces.push_back(wall);
  document.add("results", results);

  const Scene plain = scene_from_document(document);
  REQUIRE(plain.layers.size() == 1);
  CHECK(plain.layers[0].name == "results");

  SceneOptions options;
  options.quality = QualityMeasure::AspectRatio;
  const Scene rated = scene_from_document(document, options);
  REQUIRE(rated.layers.size() == 1);
  CHECK(rated.layers[0].name == "drift");
  CHECK(rated.layers[0].mesh.scalars.size() == 36);
  REQUIRE(rated.colour_bars.size() == 1);
  CHECK(rated.colour_bars.front().title == "aspect ratio (limit 3)");
  // The 10 x 1 faces' triangles are over the limit, the 1 x 1 ends are not.
  int over = 0;
  for (std::size_t i = 0; i < rated.layers[0].mesh.scalars.size(); i += 3) over += rated.layers[0].mesh.scalars[i] > 3.0f;
  CHECK(over == 8);
}
