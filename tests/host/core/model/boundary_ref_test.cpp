// Part inputs {"boundary_of": PART, "end": "near"|"far"|"all"}: read,
// written and compared exactly; refused with the excavation, the part and
// the key when PART is no earlier part; carried through the document by
// part id, so a rename of PART is followed on save.
#include "core/document/document.h"
#include "core/document/document_model.h"
#include "core/model/model_file.h"

#include "temp_folder.h"

#include <catch2/catch.hpp>

using namespace adit::core;
using namespace adit::test;

namespace {

// A tube and faces on its ends; `faces` replaces the two faces' inputs.
std::string model_text(const std::string& near_input = R"({"boundary_of": "tube", "end": "near"})",
                       const std::string& far_input = R"({"boundary_of": "tube", "end": "far"})") {
  return std::string(R"({"format": "adit-model", "version": 1,
  "material": {"E": 50000, "nu": 0.25},
  "field_stress": {"sxx": 10, "syy": 10, "szz": 10},
  "polyline_sets": [{"name": "contour", "polylines": [
     {"closed": true, "points": [[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0]]}]}],
  "excavations": [{"name": "drift", "recipe": [
     {"name": "tube", "plugin": "adit.mesher.extrusion", "parameters": {"distance": 10}, "inputs": ["contour"]},
     {"name": "near face", "plugin": "adit.mesher.quadtree_facer", "inputs": [)") +
         near_input + R"(]},
     {"name": "far face", "plugin": "adit.mesher.quadtree_facer", "inputs": [)" + far_input + R"(]}]}]})";
}

Model load_text(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  TempFolder folder;
  write_text(folder.file("m.adit"), text);
  return load_model(folder.file("m.adit"), {}, warnings);
}

std::vector<std::string> errors_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const InvalidModel& e) {
    return e.errors();
  }
  return {};
}

}  // namespace

TEST_CASE("boundary references read, save and compare exactly", "[model_file][boundary_of]") {
  std::vector<std::string> warnings;
  const Model model = load_text(model_text(), &warnings);
  CHECK(warnings.empty());
  const std::vector<RecipePart>& recipe = model.excavations.at(0).recipe;
  REQUIRE(recipe.size() == 3);
  REQUIRE(recipe[1].inputs.size() == 1);
  REQUIRE(recipe[1].inputs[0].boundary_of);
  CHECK(recipe[1].inputs[0].boundary_of->part == "tube");
  CHECK(recipe[1].inputs[0].boundary_of->end == BoundaryEnd::Near);
  CHECK(recipe[2].inputs[0].boundary_of->end == BoundaryEnd::Far);
  CHECK(recipe[1].inputs[0].polyline_set.empty());
  CHECK_FALSE(recipe[1].inputs[0].polyline);

  TempFolder folder;
  const std::string path = folder.file("saved.adit");
  save_model(model, path);
  const std::string saved = read_text(path);
  CHECK(load_model(path) == model);
  save_model(load_model(path), path);
  CHECK(read_text(path) == saved);  // nothing drifts on re-save
  const ModelJson json = ModelJson::parse(saved);
  CHECK(json["excavations"][0]["recipe"][2]["inputs"][0] == ModelJson::parse(R"({"boundary_of": "tube", "end": "far"})"));

  // "end" defaults to every loop.
  const Model all = load_text(model_text(R"({"boundary_of": "tube"})"));
  CHECK(all.excavations[0].recipe[1].inputs[0].boundary_of->end == BoundaryEnd::All);

  Model changed = model;
  changed.excavations[0].recipe[2].inputs[0].boundary_of->end = BoundaryEnd::Near;
  CHECK(changed != model);
  changed = model;
  changed.excavations[0].recipe[2].inputs[0].boundary_of->part = "near face";
  CHECK(changed != model);
  changed = model;
  changed.excavations[0].recipe[2].inputs[0].boundary_of.reset();
  changed.excavations[0].recipe[2].inputs[0].polyline_set = "contour";
  CHECK(changed != model);
}

TEST_CASE("a boundary reference to no earlier part names the excavation, part and key", "[model_errors][boundary_of]") {
  using Case = std::pair<std::string, std::vector<std::string>>;  // text, in the first error
  const std::vector<Case> cases = {
      {model_text(R"({"boundary_of": "tubes", "end": "near"})"),
       {"excavations[0].recipe[1].inputs[0].boundary_of:", "excavation 'drift' part 2 'near face'",
        "no part named 'tubes'"}},
      {model_text(R"({"boundary_of": "far face", "end": "near"})"),
       {"excavations[0].recipe[1].inputs[0].boundary_of:", "part 2 'near face'", "'far face' comes later"}},
      {model_text(R"({"boundary_of": "tube", "end": "middle"})"),
       {"excavations[0].recipe[1].inputs[0].end:", "part 2 'near face'", "'middle'"}},
      {model_text(R"({"boundary_of": 3})"), {"excavations[0].recipe[1].inputs[0].boundary_of:", "string"}},
      {model_text(R"({"boundary_of": ""})"), {"boundary_of:", "must name an earlier part"}},
  };
  for (const auto& [text, expected] : cases) {
    const std::vector<std::string> errors = errors_of(text);
    REQUIRE(errors.size() == 1);
    INFO(errors[0]);
    for (const std::string& piece : expected) CHECK(errors[0].find(piece) != std::string::npos);
  }
}

TEST_CASE("the document holds a boundary reference by part id", "[document_model][boundary_of]") {
  const Model model = load_text(model_text());
  Document doc;
  load_into_document(model, doc);
  CHECK(model_from_document(doc) == model);

  const EntityId tube = doc.find_by_name(EntityKind::SurfacePart, "tube");
  const EntityId far = doc.find_by_name(EntityKind::SurfacePart, "far face");
  const auto& face = std::get<SurfacePartData>(doc.at(far).data);
  REQUIRE(face.inputs.size() == 1);
  CHECK(face.inputs[0].boundary_of == tube);
  CHECK(face.inputs[0].end == BoundaryEnd::Far);
  CHECK(face.inputs[0].polyline_set == kNoEntity);
  // No polyline set reads it: editing the contour reaches the face through the tube.
  CHECK(doc.parts_depending_on(doc.find_by_name(EntityKind::PolylineSet, "contour")) == std::vector<EntityId>{tube});

  // Renamed, the part is still the one referred to, under its new name.
  doc.rename(tube, "drive");
  const Model renamed = model_from_document(doc);
  CHECK(renamed.excavations[0].recipe[2].inputs[0].boundary_of->part == "drive");
  CHECK(renamed.excavations[0].recipe[1].inputs[0].boundary_of->part == "drive");

  // Gone, it cannot be saved: the face's error names both.
  doc.remove(tube);
  CHECK_THROWS_WITH(model_from_document(doc),
                    Catch::Contains("surface part 'near face'") && Catch::Contains("no longer exists"));
}
