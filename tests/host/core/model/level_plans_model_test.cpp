// The model's level_plans: saved and read back the same (the drawing's path
// relative on disk, absolute in memory), and a bad entry refused naming its
// key.
#include "core/model/model_file.h"

#include "model_samples.h"
#include "temp_folder.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;
using namespace adit::test;

TEST_CASE("level plans survive a save and a load, drawing path relative on disk", "[model_file]") {
  TempFolder folder;
  write_text(folder.file("surfaces/stope.obj"), "v 0 0 0\n");
  write_text(folder.file("data/catalogue.csv"), "x,y,z\n");
  write_text(folder.file("plans/level_10.dxf"), "0\nEOF\n");
  Model model = full_model(folder.path().string());
  LevelPlanSpec plan;
  plan.name = "level 10";
  plan.drawing = folder.file("plans/level_10.dxf");
  plan.elevation = -412.5;
  plan.field = "strength_factor";
  plan.grid = "volume";
  plan.parameters.set("count", 8LL);
  plan.parameters.set("colouring", std::string("hsv_confidence"));
  model.level_plans = {plan};
  const std::string path = folder.file("with_plans.adit");
  save_model(model, path);
  CHECK(read_text(path).find("\"drawing\": \"plans/level_10.dxf\"") != std::string::npos);
  std::vector<std::string> warnings;
  const Model loaded = load_model(path, {}, &warnings);
  CHECK(warnings.empty());
  REQUIRE(loaded.level_plans.size() == 1);
  CHECK(loaded.level_plans[0] == plan);
  CHECK(loaded == model);
  Model changed = model;
  changed.level_plans[0].elevation += 1e-9;
  CHECK(changed != model);
}

TEST_CASE("a level plan without an elevation or a field, or with a missing drawing, is refused naming the key",
          "[model_file]") {
  TempFolder folder;
  write_text(folder.file("level.dxf"), "0\nEOF\n");
  const std::string start = R"({"format": "adit-model", "version": 1,
    "material": {"E": 40000.0, "nu": 0.25},
    "field_stress": {"sigma1": {"magnitude": 15, "trend": 0, "plunge": 90},
                     "sigma2": {"magnitude": 10, "trend": 90, "plunge": 0},
                     "sigma3": {"magnitude": 8, "trend": 0, "plunge": 0}},
    "level_plans": [)";
  const auto errors_of = [&](const std::string& entry) {
    const std::string path = folder.file("plan.adit");
    write_text(path, start + entry + "]}");
    try {
      load_model(path);
    } catch (const InvalidModel& e) {
      std::string all;
      for (const std::string& line : e.errors()) all += line + "\n";
      return all;
    }
    return std::string();
  };
  CHECK_THAT(errors_of(R"({"name": "a", "drawing": "level.dxf", "field": "sigma1"})"),
             Catch::Contains("level_plans[0].elevation"));
  CHECK_THAT(errors_of(R"({"name": "a", "drawing": "level.dxf", "elevation": 10})"),
             Catch::Contains("level_plans[0].field"));
  CHECK_THAT(errors_of(R"({"name": "a", "drawing": "absent.dxf", "elevation": 10, "field": "sigma1"})"),
             Catch::Contains("level_plans[0].drawing"));
  CHECK_THAT(errors_of(R"({"name": "a", "drawing": "level.dxf", "elevation": 1e12, "field": "sigma1"})"),
             Catch::Contains("level_plans[0].elevation"));
  CHECK(errors_of(R"({"name": "a", "drawing": "level.dxf", "elevation": 10, "field": "sigma1"})").empty());
}
