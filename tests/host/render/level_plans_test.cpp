// Level plans: a model's level_plans entry opens as the drawing placed at
// its elevation and a plan cutting plane of its field there, beneath it;
// keep_level_plan leaves only those two in the scene.
#include "core/document/document.h"
#include "render/document_loading.h"
#include "render/level_plans.h"
#include "render/visual_layers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace adit;

namespace {

const char* const kModelStart = R"({"format": "adit-model", "version": 1,
  "material": {"E": 40000.0, "nu": 0.25},
  "field_stress": {"sigma1": {"magnitude": 15, "trend": 0, "plunge": 90},
                   "sigma2": {"magnitude": 10, "trend": 90, "plunge": 0},
                   "sigma3": {"magnitude": 8, "trend": 0, "plunge": 0}},
  "polyline_sets": [{"name": "elsewhere", "polylines": [{"points": [[0, 0, 100], [5, 0, 100]]}]}],
)";

fs::path folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("adit-level-plans-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A 2D drawing (z = 0): one closed 20 x 10 m drift outline and a line.
const char* const kDrawing =
    "0\nSECTION\n2\nENTITIES\n0\nPOLYLINE\n8\nDRIFTS\n66\n1\n70\n1\n10\n0.0\n20\n0.0\n30\n0.0\n"
    "0\nVERTEX\n8\nDRIFTS\n10\n2.0\n20\n2.0\n30\n0.0\n0\nVERTEX\n8\nDRIFTS\n10\n22.0\n20\n2.0\n30\n0.0\n"
    "0\nVERTEX\n8\nDRIFTS\n10\n22.0\n20\n12.0\n30\n0.0\n0\nVERTEX\n8\nDRIFTS\n10\n2.0\n20\n12.0\n30\n0.0\n"
    "0\nSEQEND\n8\nDRIFTS\n0\nLINE\n8\n0\n10\n0.0\n20\n0.0\n30\n0.0\n11\n24.0\n21\n14.0\n31\n0.0\n"
    "0\nENDSEC\n0\nEOF\n";

// velocity = 5000 + 10 x on x, y in 0..24 (4 m), z in -40..0 (10 m), confidence 1.
std::string grid_points() {
  std::string text = "x,y,z,velocity,confidence\n";
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 6; ++j)
      for (int i = 0; i <= 6; ++i)
        text += std::to_string(4 * i) + "," + std::to_string(4 * j) + "," + std::to_string(-40 + 10 * k) + "," +
                std::to_string(5000 + 40 * i) + ",1\n";
  return text;
}

}  // namespace

TEST_CASE("a level plan opens as its drawing at its elevation over a plan cutting plane of its field") {
  const fs::path dir = folder("open");
  std::ofstream(dir / "level.dxf") << kDrawing;
  std::ofstream(dir / "velocity.csv") << grid_points();
  std::ofstream(dir / "model.adit") << kModelStart << R"(
  "datasets": [{"name": "velocity", "file": "velocity.csv", "importer": "adit.importer.array_csv"}],
  "level_plans": [{"name": "level -25", "drawing": "level.dxf", "elevation": -25, "field": "velocity",
                   "grid": "velocity", "parameters": {"count": 6, "min": "5000", "max": "5240"}}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents = render::read_model((dir / "model.adit").string(), registry, progress);
  for (const std::string& w : contents.warnings) UNSCOPED_INFO(w);
  REQUIRE(contents.model.level_plans.size() == 1);
  CHECK(contents.model.level_plans[0].elevation == -25.0);
  core::Document document;
  render::fill_document(contents, document);

  const core::EntityId drawing_id = document.find_by_name(core::EntityKind::PolylineSet, "level -25 drawing");
  REQUIRE(drawing_id != core::kNoEntity);
  const auto& drawing = std::get<core::PolylineSetData>(document.at(drawing_id).data);
  REQUIRE(drawing.polylines.size() == 2);
  const double lift = render::drawing_lift(drawing.polylines);
  CHECK(lift == Approx(std::hypot(24.0, 14.0) / 1000));  // 1/1000 of the drawing's diagonal
  for (const Polyline& line : drawing.polylines)
    for (const Vec3& p : line.points) CHECK(p.z == Approx(-25.0 + lift));
  const core::EntityId layer_id = document.find_by_name(core::EntityKind::VisualLayer, "level -25");
  REQUIRE(layer_id != core::kNoEntity);
  const auto& layer = std::get<core::VisualLayerData>(document.at(layer_id).data);
  CHECK(layer.plugin == "adit.visualizer.cutting_plane");
  CHECK(layer.parameters.text("orientation") == "plan");
  CHECK(layer.parameters.text("positions") == "-25");
  CHECK(layer.parameters.text("field") == "velocity");
  CHECK(layer.parameters.integer("count") == 6);

  render::VisualLayerBuilder builder(registry);
  std::vector<std::string> errors;
  render::Scene scene = render::scene_with_layers(document, builder, {}, errors);
  for (const std::string& e : errors) UNSCOPED_INFO(e);
  REQUIRE(errors.empty());
  render::keep_level_plan(scene, "level -25");
  std::size_t plane_triangles = 0;
  bool drawing_drawn = false;
  for (const render::SceneLayer& l : scene.layers) {
    CHECK((l.name == "level -25" || l.name == "level -25 drawing"));
    if (l.name == "level -25" && l.kind == render::LayerKind::Triangles) {
      plane_triangles += l.mesh.indices.size() / 3;
      for (const Vec3& p : l.mesh.positions) CHECK(p.z == Approx(-25.0));
    }
    if (l.name == "level -25 drawing") drawing_drawn = true;
  }
  CHECK(plane_triangles > 50);
  CHECK(drawing_drawn);
  REQUIRE(scene.colour_bars.size() == 1);
  CHECK(scene.colour_bars[0].title == "velocity");
}

TEST_CASE("a level plan with a parameter the cutting plane does not have is a warning naming the plan") {
  const fs::path dir = folder("bad-parameter");
  std::ofstream(dir / "level.dxf") << kDrawing;
  std::ofstream(dir / "model.adit") << kModelStart << R"(
  "level_plans": [{"name": "level 0", "drawing": "level.dxf", "elevation": 0, "field": "sigma1",
                   "parameters": {"colour": "red"}}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents = render::read_model((dir / "model.adit").string(), registry, progress);
  REQUIRE_FALSE(contents.warnings.empty());
  CHECK_THAT(contents.warnings.back(), Catch::Contains("level plan 'level 0'") && Catch::Contains("colour"));
}
