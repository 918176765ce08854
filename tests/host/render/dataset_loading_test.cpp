// A model's datasets are read when it opens (render::read_model), by the
// importer it names with the parameters its entry stores; one the importer
// refuses is a warning and the model still opens (a missing file is refused
// by the model's own check).
#include "core/document/document.h"
#include "render/document_loading.h"

#include <catch2/catch.hpp>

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
  "datasets": [)";

fs::path folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("adit-dataset-loading-" + name);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("a model's catalogue dataset is read with the parameters of its entry") {
  const fs::path dir = folder("parameters");
  std::ofstream(dir / "events.csv")
      << "E;N;Z;Mag\n1000000.25;6000000.5;120;1.5\n1000001;6000001;130;0.5\n";
  std::ofstream(dir / "model.adit")
      << kModelStart
      << R"({"name": "events", "file": "events.csv", "importer": "adit.importer.catalogue_csv",
             "parameters": {"x_column": "E", "y_column": "N", "z_positive": "down"}}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents =
      render::read_model((dir / "model.adit").string(), registry, progress);
  INFO(contents.warnings.size());
  REQUIRE(contents.dataset_contents.size() == 1);
  REQUIRE(contents.dataset_contents[0].point_sets.size() == 1);
  const PointSet& events = contents.dataset_contents[0].point_sets[0];
  REQUIRE(events.positions.size() == 2);
  CHECK(events.positions[0].x == 1000000.25);
  CHECK(events.positions[0].z == -120.0);  // z_positive = down from the entry

  core::Document document;
  render::fill_document(contents, document);
  const core::EntityId id = document.find_by_name(core::EntityKind::Dataset, "events");
  REQUIRE(id != core::kNoEntity);
  const auto& data = std::get<core::DatasetData>(document.at(id).data);
  CHECK(data.point_sets.at(0).positions.size() == 2);
  CHECK(data.parameters.text("x_column") == "E");
}

TEST_CASE("a dataset file the importer refuses is a warning, and the model opens") {
  const fs::path dir = folder("refused");
  std::ofstream(dir / "bad.csv") << "x,y,z\n1,2,oops\n";
  std::ofstream(dir / "model.adit")
      << kModelStart
      << R"({"name": "events", "file": "bad.csv", "importer": "adit.importer.catalogue_csv"}]})";
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  SilentProgress progress;
  const render::ModelContents contents =
      render::read_model((dir / "model.adit").string(), registry, progress);
  REQUIRE(contents.dataset_contents.size() == 1);
  CHECK(contents.dataset_contents[0].point_sets.empty());
  REQUIRE_FALSE(contents.warnings.empty());
  CHECK_THAT(contents.warnings.back(),
             Catch::Contains("dataset 'events'") && Catch::Contains("bad.csv:2"));
}
