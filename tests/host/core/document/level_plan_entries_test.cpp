// Level plans in a document save as their "level_plans" entries again, not
// as the drawing polyline set and plane layer they open as; edits of the
// layer go into the entry; a plan whose layer was removed or made another
// kind of plane stops being one (what the user sees is saved).
#include "core/document/level_plan_entries.h"
#include "core/document/document_model.h"

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

LevelPlanSpec level_10() {
  LevelPlanSpec plan;
  plan.name = "level 10";
  plan.drawing = "/data/mine/level_10.dxf";
  plan.elevation = 10;
  plan.field = "velocity";
  plan.grid = "tomography";
  plan.parameters.set("min", std::string("4900"));  // text, as the model file has it
  plan.parameters.set("count", 9LL);
  return plan;
}

// What render::fill_document makes of the plan: its drawing, its layer (the
// entry's values typed by the plugin: "4900" as 4900), and the kept entry.
struct Opened {
  EntityId drawing, layer;
};
Opened open_plan(Document& doc, const LevelPlanSpec& plan) {
  Model model;
  model.level_plans.push_back(plan);
  model.visuals.push_back({"walls", "adit.visualizer.wall_contours", {}, true});
  load_into_document(model, doc);
  REQUIRE(doc.settings().level_plans.size() == 1);
  CHECK(doc.settings().level_plans[0].layer == kNoEntity);  // read, not opened yet
  Opened opened;
  opened.drawing = doc.add(plan.name + " drawing",
                           PolylineSetData{{Polyline{"", "", {{0, 0, 10}, {5, 0, 10}}, false}}});
  VisualLayerData layer{"adit.visualizer.cutting_plane", {}, true};
  layer.parameters.set("orientation", std::string("plan"));
  layer.parameters.set("positions", std::string("10"));
  layer.parameters.set("field", plan.field);
  layer.parameters.set("grid", plan.grid);
  layer.parameters.set("min", 4900.0);
  layer.parameters.set("count", 9LL);
  layer.parameters.set("opacity", 1.0);
  opened.layer = doc.add(plan.name, layer);
  DocumentSettings settings = doc.settings();
  settings.level_plans[0].layer = opened.layer;
  settings.level_plans[0].drawing = opened.drawing;
  settings.level_plans[0].opened_parameters = layer.parameters;
  doc.set_settings(settings);
  return opened;
}

VisualLayerData& layer_of(EntityData& data) {
  return std::get<VisualLayerData>(data);
}

}  // namespace

TEST_CASE("a level plan saves as its entry, not as a polyline set and a layer",
          "[document_model][level_plans]") {
  Document doc;
  const LevelPlanSpec plan = level_10();
  const Opened opened = open_plan(doc, plan);
  const Model saved = model_from_document(doc);
  REQUIRE(saved.level_plans.size() == 1);
  CHECK(saved.level_plans[0] == plan);  // "4900" stays text
  CHECK(saved.polyline_sets.empty());
  REQUIRE(saved.visuals.size() == 1);
  CHECK(saved.visuals[0].name == "walls");
  CHECK(saved_visual_layers(doc) ==
        std::vector<EntityId>{doc.find_by_name(EntityKind::VisualLayer, "walls")});
  CHECK(level_plan_entities(doc) == std::set<EntityId>{opened.drawing, opened.layer});

  // Read back, the entry is the same.
  Document again;
  load_into_document(saved, again);
  REQUIRE(again.settings().level_plans.size() == 1);
  CHECK(again.settings().level_plans[0].spec == plan);
  CHECK(model_from_document(again).level_plans == saved.level_plans);
}

TEST_CASE("edits of a level plan's layer go into its entry", "[document_model][level_plans]") {
  Document doc;
  const Opened opened = open_plan(doc, level_10());
  EntityData data = doc.at(opened.layer).data;
  layer_of(data).parameters.set("positions", std::string("12.5"));
  layer_of(data).parameters.set("field", std::string("sigma1"));
  layer_of(data).parameters.set("grid", std::string(""));
  layer_of(data).parameters.set("min", 20.0);     // an entry parameter, edited
  layer_of(data).parameters.set("opacity", 0.5);  // a default, edited
  doc.set_data(opened.layer, data);
  doc.rename(opened.layer, "level 12.5");
  const LevelPlanSpec saved = model_from_document(doc).level_plans.at(0);
  CHECK(saved.name == "level 12.5");
  CHECK(saved.drawing == "/data/mine/level_10.dxf");
  CHECK(saved.elevation == 12.5);
  CHECK(saved.field == "sigma1");
  CHECK(saved.grid.empty());
  CHECK(saved.parameters.real("min") == 20.0);
  CHECK(saved.parameters.integer("count") == 9);
  CHECK(saved.parameters.real("opacity") == 0.5);
  CHECK(saved.parameters.all().size() == 3);
}

TEST_CASE("a level plan stops being one when its layer goes or becomes another plane",
          "[document_model][level_plans]") {
  SECTION("the layer removed: no entry, the drawing saves as what it is, a polyline set") {
    Document doc;
    const Opened opened = open_plan(doc, level_10());
    doc.remove(opened.layer);
    const Model saved = model_from_document(doc);
    CHECK(saved.level_plans.empty());
    REQUIRE(saved.polyline_sets.size() == 1);
    CHECK(saved.polyline_sets[0].name == "level 10 drawing");
  }
  SECTION("several positions or another orientation: the layer saves as a visual") {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"positions", "5, 10"},
                                     {"positions", "low"},
                                     {"orientation", "east-west"}}) {
      Document doc;
      const Opened opened = open_plan(doc, level_10());
      EntityData data = doc.at(opened.layer).data;
      layer_of(data).parameters.set(key, value);
      doc.set_data(opened.layer, data);
      const Model saved = model_from_document(doc);
      CHECK(saved.level_plans.empty());
      CHECK(saved.visuals.size() == 2);
      CHECK(saved.polyline_sets.size() == 1);
      CHECK(saved_visual_layers(doc).size() == 2);
    }
  }
  SECTION("a plan whose drawing did not open is saved as it was read") {
    Document doc;
    Model model;
    model.level_plans.push_back(level_10());
    load_into_document(model, doc);
    CHECK(model_from_document(doc).level_plans == model.level_plans);
  }
}
