// The document's commands: undo restores exactly the state before, redo
// exactly the state after, ids stay stable.
#include "core/document/commands.h"
#include "core/document/document_model.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

PolylineSetData line_to(double x) {
  return PolylineSetData{{Polyline{"l", "", {{0, 0, 0}, {x, 0, 0}}, false}}};
}

// The document's whole state as comparable data: the model it would save,
// plus ids and names of every entity (the model alone drops ids).
struct Snapshot {
  Model model;
  std::vector<std::pair<EntityId, std::string>> entities;
  bool operator==(const Snapshot& o) const { return model == o.model && entities == o.entities; }
};

Snapshot snapshot(const Document& d) {
  Snapshot s{model_from_document(d), {}};
  for (EntityId id : d.ids()) s.entities.emplace_back(id, d.at(id).name);
  return s;
}

struct Fixture {
  Document doc;
  UndoStack stack{doc};
  EntityId contour = kNoEntity, part = kNoEntity, layer = kNoEntity, tunnel = kNoEntity;
  Fixture() {
    contour = doc.add("contour", line_to(1));
    tunnel = doc.add("tunnel", ExcavationData{});
    SurfacePartData p;
    p.excavation = tunnel;
    p.plugin = "adit.extrude";
    p.parameters.set("element_size", 0.5);
    p.inputs = {PartInputRef{contour, {}}};
    part = doc.add("tube", p);
    ExcavationData e;
    e.parts = {part};
    doc.set_data(tunnel, e);
    layer = doc.add("contours", VisualLayerData{"adit.wall-contours", {}, true});
  }
};

}  // namespace

TEST_CASE("every command's undo and redo restore the exact states", "[commands]") {
  Fixture f;
  std::vector<Snapshot> states{snapshot(f.doc)};
  auto push = [&](std::unique_ptr<UndoCommand> c) {
    f.stack.push(std::move(c));
    f.stack.break_merge();
    states.push_back(snapshot(f.doc));
    CHECK_FALSE(states.back() == states[states.size() - 2]);  // each one changed something
  };
  push(std::make_unique<AddEntityCommand>("path", line_to(7)));
  push(std::make_unique<RenameEntityCommand>(f.contour, "arch"));
  push(std::make_unique<SetEntityDataCommand>(f.contour, line_to(2), "Move vertex"));
  push(std::make_unique<SetParameterCommand>(f.part, "element_size", 0.25));
  push(std::make_unique<SetParameterCommand>(f.part, "divisions", 8LL));  // new parameter
  push(std::make_unique<SetParameterCommand>(kNoEntity, "tolerance", 1e-9));  // analysis
  FieldStressSpec fs;
  fs.components = {10, 20, 30, 0, 0, 0};
  push(std::make_unique<SetFieldStressCommand>(fs));
  MaterialSpec m;
  m.E = 12345;
  m.nu = 0.3;
  push(std::make_unique<SetMaterialCommand>(m));
  push(SetVisualLayerCommand::visible(f.layer, false));
  push(SetVisualLayerCommand::plugin(f.layer, "adit.isosurface"));
  push(std::make_unique<RemoveEntityCommand>(f.layer));

  for (std::size_t i = states.size() - 1; i > 0; --i) {
    f.stack.undo();
    INFO("after undo to step " << i - 1);
    CHECK(snapshot(f.doc) == states[i - 1]);
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    f.stack.redo();
    INFO("after redo to step " << i);
    CHECK(snapshot(f.doc) == states[i]);
  }
}

TEST_CASE("undo of a remove brings back the same id and data", "[commands]") {
  Fixture f;
  f.stack.push(std::make_unique<RemoveEntityCommand>(f.contour));
  CHECK_FALSE(f.doc.contains(f.contour));
  CHECK(f.stack.undo_text() == "Remove polyline set 'contour'");
  f.stack.undo();
  REQUIRE(f.doc.contains(f.contour));
  CHECK(f.doc.at(f.contour).name == "contour");
  // The part's recipe still points at it.
  CHECK(f.doc.parts_depending_on(f.contour) == std::vector<EntityId>{f.part});
}

TEST_CASE("redo of an add gives the same id each time", "[commands]") {
  Fixture f;
  auto add = std::make_unique<AddEntityCommand>("grid", GridData{});
  AddEntityCommand* raw = add.get();
  f.stack.push(std::move(add));
  const EntityId id = raw->id();
  CHECK(f.doc.contains(id));
  f.stack.undo();
  CHECK_FALSE(f.doc.contains(id));
  f.doc.add("other", line_to(3));  // an id handed out meanwhile
  f.stack.redo();
  CHECK(f.doc.contains(id));
  CHECK(f.doc.at(id).kind() == EntityKind::Grid);
}

TEST_CASE("a slider drag on a parameter is one step", "[commands][merge]") {
  Fixture f;
  for (int i = 1; i <= 20; ++i)
    f.stack.push(std::make_unique<SetParameterCommand>(f.part, "element_size", 0.5 + 0.01 * i));
  CHECK(f.stack.count() == 1);
  auto params = [&] { return std::get<SurfacePartData>(f.doc.at(f.part).data).parameters; };
  CHECK(params().real("element_size") == Approx(0.7));
  f.stack.undo();
  CHECK(params().real("element_size") == 0.5);
  // Another parameter or another target is another step.
  f.stack.redo();
  f.stack.push(std::make_unique<SetParameterCommand>(f.part, "divisions", 3LL));
  f.stack.push(std::make_unique<SetParameterCommand>(kNoEntity, "element_size", 1.0));
  CHECK(f.stack.count() == 3);
}

TEST_CASE("dragging a vertex merges when asked, and back to start is no step", "[commands][merge]") {
  Fixture f;
  for (double x = 1.5; x <= 3; x += 0.5)
    f.stack.push(std::make_unique<SetEntityDataCommand>(f.contour, line_to(x), "Move vertex", true));
  CHECK(f.stack.count() == 1);
  f.stack.push(std::make_unique<SetEntityDataCommand>(f.contour, line_to(1), "Move vertex", true));
  CHECK(f.stack.count() == 0);
  // Without merge_repeats each edit is a step.
  f.stack.push(std::make_unique<SetEntityDataCommand>(f.contour, line_to(2)));
  f.stack.push(std::make_unique<SetEntityDataCommand>(f.contour, line_to(3)));
  CHECK(f.stack.count() == 2);
}

TEST_CASE("field stress and material edits merge and drop no-ops", "[commands][merge]") {
  Fixture f;
  const FieldStressSpec original = f.doc.settings().field_stress;
  for (double s = 1; s <= 5; ++s) {
    FieldStressSpec fs;
    fs.components = {s, s, s, 0, 0, 0};
    f.stack.push(std::make_unique<SetFieldStressCommand>(fs));
  }
  CHECK(f.stack.count() == 1);
  f.stack.push(std::make_unique<SetFieldStressCommand>(original));
  CHECK(f.stack.count() == 0);
  MaterialSpec m = f.doc.settings().material;
  f.stack.push(std::make_unique<SetMaterialCommand>(m));  // unchanged
  CHECK(f.stack.count() == 0);
}

TEST_CASE("commands on the wrong kind of entity throw and record nothing", "[commands]") {
  Fixture f;
  CHECK_THROWS_AS(f.stack.push(std::make_unique<SetParameterCommand>(f.contour, "x", 1.0)), Error);
  CHECK_THROWS_AS(f.stack.push(SetVisualLayerCommand::visible(f.part, false)), Error);
  CHECK_THROWS_AS(f.stack.push(std::make_unique<RemoveEntityCommand>(9999)), Error);
  CHECK(f.stack.count() == 0);
}

TEST_CASE("observers see undo and redo too", "[commands]") {
  Fixture f;
  int changes = 0;
  f.doc.subscribe([&](const DocumentChange&) { ++changes; });
  f.stack.push(std::make_unique<RenameEntityCommand>(f.contour, "x"));
  f.stack.undo();
  f.stack.redo();
  CHECK(changes == 3);
}

TEST_CASE("commands report an approximate size", "[commands]") {
  Fixture f;
  PolylineSetData big;
  big.polylines.push_back(Polyline{"big", "", std::vector<Vec3>(10000), false});
  auto add = std::make_unique<AddEntityCommand>("big", big);
  CHECK(add->approximate_bytes() >= 10000 * sizeof(Vec3));
  f.stack.push(std::move(add));
  CHECK(f.stack.memory_bytes() >= 10000 * sizeof(Vec3));
}
