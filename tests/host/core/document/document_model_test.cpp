// Model <-> Document: what a document saves is what it was loaded from.
#include "core/document/document_model.h"

#include "core/model/model_file.h"

#include "../model/model_samples.h"
#include "../model/temp_folder.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

TEST_CASE("model -> document -> model is the identity", "[document_model]") {
  const Model model = test::full_model("/data/mine");
  Document doc;
  load_into_document(model, doc);
  CHECK(model_from_document(doc) == model);

  // Entities as documented: sets, each excavation then its parts, grids,
  // datasets, visuals.
  CHECK(doc.ids(EntityKind::PolylineSet).size() == 2);
  CHECK(doc.ids(EntityKind::Excavation).size() == 2);
  CHECK(doc.ids(EntityKind::SurfacePart).size() == 2);
  CHECK(doc.ids(EntityKind::Grid).size() == 2);
  CHECK(doc.ids(EntityKind::Dataset).size() == 1);
  CHECK(doc.ids(EntityKind::VisualLayer).size() == 2);
  const EntityId contour = doc.find_by_name(EntityKind::PolylineSet, "contour");
  const EntityId sections = doc.find_by_name(EntityKind::PolylineSet, "sections");
  CHECK(doc.parts_depending_on(contour).size() == 1);
  CHECK(doc.parts_depending_on(sections).size() == 1);
  const EntityId grid = doc.find_by_name(EntityKind::Grid, "box");
  const Grid3D& lattice = std::get<GridData>(doc.at(grid).data).grid;
  CHECK(lattice.dims == std::array<int, 3>{21, 22, 7});
  CHECK(lattice.spacing.x == 1.0);
}

TEST_CASE("document save and load round trip through a file", "[document_model]") {
  test::TempFolder folder;
  test::write_text(folder.file("surfaces/stope.obj"), "v 0 0 0\n");
  test::write_text(folder.file("data/catalogue.csv"), "x,y,z\n");
  Document doc;
  load_into_document(test::full_model(folder.path().string()), doc);
  // Results are not saved: add one, it must not appear in the file.
  DatasetData result;
  result.point_sets.push_back(PointSet{"probe", {{0, 0, 0}}, {}});
  doc.add("results", result);

  save_model(model_from_document(doc), folder.file("m.adit"));
  Document reloaded;
  load_into_document(load_model(folder.file("m.adit")), reloaded);
  CHECK(model_from_document(reloaded) == model_from_document(doc));
  CHECK(reloaded.ids(EntityKind::Dataset).size() == 1);
}

TEST_CASE("loaders fill surfaces and datasets", "[document_model]") {
  Model model = test::full_model("/data/mine");
  ModelFileLoaders loaders;
  int surfaces = 0;
  loaders.surface = [&](const ExcavationSpec& e) {
    ++surfaces;
    TriangleSurface s;
    s.name = e.name;
    s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    s.triangles = {{0, 1, 2}};
    return s;
  };
  loaders.dataset = [&](const DatasetSpec&) {
    DatasetData d;
    d.point_sets.push_back(PointSet{"events", {{1, 2, 3}}, {}});
    return d;
  };
  Document doc;
  load_into_document(model, doc, loaders);
  CHECK(surfaces == 1);  // only the excavation given by a file
  const EntityId stope = doc.find_by_name(EntityKind::Excavation, "stope");
  CHECK(std::get<ExcavationData>(doc.at(stope).data).mesh.triangles.size() == 1);
  const EntityId events = doc.find_by_name(EntityKind::Dataset, "events");
  const auto& data = std::get<DatasetData>(doc.at(events).data);
  CHECK(data.point_sets.size() == 1);
  CHECK(data.source_file == "/data/mine/data/catalogue.csv");
  CHECK(model_from_document(doc) == model);
}

TEST_CASE("saving a recipe whose input set was removed is refused", "[document_model]") {
  Document doc;
  load_into_document(test::full_model("/data/mine"), doc);
  doc.remove(doc.find_by_name(EntityKind::PolylineSet, "contour"));
  CHECK_THROWS_AS(model_from_document(doc), Error);
}

TEST_CASE("two referenced polyline sets with one name are refused", "[document_model]") {
  Document doc;
  load_into_document(test::full_model("/data/mine"), doc);
  doc.rename(doc.find_by_name(EntityKind::PolylineSet, "sections"), "contour");
  CHECK_THROWS_AS(model_from_document(doc), Error);
}

TEST_CASE("an unknown input set is refused with its key", "[document_model]") {
  Model model = test::full_model("/data/mine");
  model.excavations[0].recipe[1].inputs[0].polyline_set = "gone";
  Document doc;
  try {
    load_into_document(model, doc);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()) == "excavations[0].recipe[1].inputs[0]: no polyline set named 'gone'");
  }
}
