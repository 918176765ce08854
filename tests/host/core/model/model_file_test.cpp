// Model files: load(save(model)) is the same model, saved files are stable
// byte for byte, paths are stored relative to the model file.
#include "core/model/model_file.h"

#include "model_samples.h"
#include "temp_folder.h"

#include <catch2/catch.hpp>

#include <regex>

using namespace adit;
using namespace adit::core;
using namespace adit::test;

namespace {
void create_referenced_files(const TempFolder& folder) {
  write_text(folder.file("surfaces/stope.obj"), "v 0 0 0\n");
  write_text(folder.file("data/catalogue.csv"), "x,y,z\n");
}
}  // namespace

TEST_CASE("load(save(model)) gives the same model", "[model_file]") {
  TempFolder folder;
  create_referenced_files(folder);
  const Model model = full_model(folder.path().string());
  const std::string path = folder.file("full.adit");
  save_model(model, path);

  std::vector<std::string> warnings;
  const Model loaded = load_model(path, {}, &warnings);
  CHECK(warnings.empty());
  CHECK(loaded == model);

  // A second save writes the same bytes: nothing drifts on re-save.
  const std::string first = read_text(path);
  save_model(loaded, path);
  CHECK(read_text(path) == first);
}

TEST_CASE("equality notices a change anywhere", "[model_file]") {
  TempFolder folder;
  const Model model = full_model(folder.path().string());
  Model changed = model;
  changed.excavations[0].recipe[0].inputs[1].polyline->points[1].z += 1e-9;
  CHECK(changed != model);
  changed = model;
  changed.excavations[0].recipe[0].parameters.set("divisions", 12.0);  // real, not integer
  CHECK(changed != model);
  changed = model;
  changed.visuals[1].visible = true;
  CHECK(changed != model);
  changed = model;
  changed.field_stress.gravity->k[1] = 1.0;
  CHECK(changed != model);
}

TEST_CASE("paths are relative to the model file on disk, absolute in memory", "[model_file]") {
  TempFolder folder;
  create_referenced_files(folder);
  const Model model = full_model(folder.path().string());
  const std::string path = folder.file("models/full.adit");
  std::filesystem::create_directories(folder.file("models"));
  save_model(model, path);

  const ModelJson j = read_model_json(path);
  CHECK(j["excavations"][1]["surface"] == "../surfaces/stope.obj");
  CHECK(j["datasets"][0]["file"] == "../data/catalogue.csv");
  CHECK(j["format"] == "adit-model");
  CHECK(j["version"] == 1);

  // Moving model and data together keeps the references working.
  const Model loaded = load_model(path);
  CHECK(loaded.excavations[1].surface == folder.file("surfaces/stope.obj"));
  CHECK(std::filesystem::path(loaded.datasets[0].file).is_absolute());
}

TEST_CASE("integer and real parameters keep their types", "[model_file]") {
  TempFolder folder;
  create_referenced_files(folder);
  save_model(full_model(folder.path().string()), folder.file("m.adit"));
  const std::string text = read_text(folder.file("m.adit"));
  CHECK(text.find("\"divisions\": 12,") != std::string::npos);
  CHECK(text.find("\"cohesion\": 12.5") != std::string::npos);
  const Model loaded = load_model(folder.file("m.adit"));
  const auto& params = loaded.excavations[0].recipe[0].parameters.all();
  CHECK(std::holds_alternative<long long>(params.at("divisions")));
  CHECK(std::holds_alternative<double>(params.at("element_size")));
}

TEST_CASE("a hand-written minimal model loads with defaults", "[model_file]") {
  TempFolder folder;
  write_text(folder.file("sphere.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), R"({
    "format": "adit-model", "version": 1,
    "material": {"E": 50000, "nu": 0.25},
    "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
    "excavations": [{"name": "sphere", "surface": "sphere.obj"}]
  })");
  const Model m = load_model(folder.file("m.adit"));
  CHECK(m.axes == Axes{});
  CHECK(m.units.length == "m");
  CHECK(m.material.E == 50000);
  CHECK(m.field_stress.form == FieldStressSpec::Form::Components);
  CHECK(m.field_stress.components == StressTensor{10, 10, 10, 0, 0, 0});
  CHECK_FALSE(m.field_stress.gravity.has_value());
  REQUIRE(m.excavations.size() == 1);
  CHECK(m.excavations[0].surface == folder.file("sphere.obj"));
  CHECK(m.analysis.strength_factor == StrengthFactorMethod::StressRatio);
}

TEST_CASE("overrides apply before validation", "[model_file]") {
  TempFolder folder;
  write_text(folder.file("a.obj"), "v 0 0 0\n");
  write_text(folder.file("b.obj"), "v 0 0 0\n");
  write_text(folder.file("m.adit"), R"({
    "format": "adit-model", "version": 1,
    "material": {"E": 50000, "nu": 0.25},
    "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
    "excavations": [{"name": "a", "surface": "a.obj"}]
  })");
  LoadOptions options;
  options.overrides = {"material.E=20000", "field_stress.sxx=30", "excavations[0].surface=b.obj",
                       "analysis.parameters.tolerance=1e-6"};
  const Model m = load_model(folder.file("m.adit"), options);
  CHECK(m.material.E == 20000);
  CHECK(m.field_stress.components[0] == 30);
  CHECK(m.excavations[0].surface == folder.file("b.obj"));
  CHECK(m.analysis.parameters.real("tolerance") == 1e-6);

  options.overrides = {"material.nu=0.5"};
  try {
    load_model(folder.file("m.adit"), options);
    FAIL("no error");
  } catch (const InvalidModel& e) {
    REQUIRE(e.errors().size() == 1);
    CHECK(e.errors()[0] == "material.nu: must be in [0, 0.5)");
  }
  options.overrides = {"excavations[3].surface=b.obj"};
  CHECK_THROWS_AS(load_model(folder.file("m.adit"), options), InvalidModel);
}

TEST_CASE("require_files=false loads a model whose files are not there yet", "[model_file]") {
  TempFolder folder;
  write_text(folder.file("m.adit"), R"({
    "format": "adit-model", "version": 1,
    "material": {"E": 50000, "nu": 0.25},
    "field_stress": {"sxx": 10},
    "excavations": [{"name": "a", "surface": "later/a.obj"}]
  })");
  CHECK_THROWS_AS(load_model(folder.file("m.adit")), InvalidModel);
  LoadOptions options;
  options.require_files = false;
  CHECK(load_model(folder.file("m.adit"), options).excavations[0].surface ==
        folder.file("later/a.obj"));
}

TEST_CASE("saved files are laid out for people", "[model_file]") {
  TempFolder folder;
  create_referenced_files(folder);
  save_model(full_model(folder.path().string()), folder.file("m.adit"));
  const std::string text = read_text(folder.file("m.adit"));
  CHECK(text.rfind("{\n  \"format\": \"adit-model\",\n  \"version\": 1,\n", 0) == 0);
  CHECK(text.find("\"origin\": [-10.0, -10.5, -3.0]") != std::string::npos);
  CHECK(std::regex_search(text, std::regex("\n +\\[4\\.0, 0\\.0, 3\\.0\\],\n")));  // a point per line
  // And it is the same JSON as the plain dump.
  CHECK(ModelJson::parse(text) == model_to_json(full_model(folder.path().string()), folder.path().string()));
}
