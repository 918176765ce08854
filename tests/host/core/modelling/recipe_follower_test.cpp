// Parts from recipes and the RecipeFollower with the real mesher plugins:
// an extruded square closed by two faces meshes to a closed box; moving a
// contour vertex rebuilds it (a different prism, still closed), undo gives
// back the former mesh exactly; an extrusion with its ends closed on its own
// boundary stays closed however far the contour or path moves; a recipe
// that cannot mesh is reported and leaves the rest of the document alone.
#include "core/document/commands.h"
#include "core/modelling/polyline_commands.h"
#include "core/modelling/polyline_edits.h"
#include "core/modelling/recipe_follower.h"
#include "core/modelling/recipe_parts.h"
#include "core/plugins/plugin_registry.h"

#include "mesh_invariants.h"

#include <adit/error.h>
#include <adit/mesher.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

const PluginRegistry& registry() {
  static const PluginRegistry& r = [] () -> const PluginRegistry& {
    static PluginRegistry loaded({ADIT_BUILD_PLUGIN_DIR});
    loaded.rescan();
    return loaded;
  }();
  return r;
}

MesherFactory plugin_meshers() {
  return [](const std::string& id) -> std::shared_ptr<const Mesher> { return registry().create<Mesher>(id); };
}

const std::vector<ParamDesc>& descs(const std::string& plugin) {
  const ComponentEntry* entry = registry().find(plugin);
  REQUIRE(entry);
  return entry->parameters;
}

struct Model3D {
  Document document;
  UndoStack stack{document};
  std::vector<std::string> errors, infos;
  RecipeFollower follower{document, plugin_meshers(),
                          {[this](const std::string& m) { errors.push_back(m); },
                           [this](const std::string& m) { infos.push_back(m); }}};
  SilentProgress progress;

  const TriangleSurface& mesh(EntityId excavation) const {
    return std::get<ExcavationData>(document.at(excavation).data).mesh;
  }
  CreatedPart part(const std::string& plugin, std::vector<EntityId> inputs, ParamValues overrides,
                   EntityId excavation = kNoEntity) {
    PartRecipe recipe;
    recipe.plugin = plugin;
    recipe.parameter_descs = descs(plugin);
    recipe.overrides = std::move(overrides);
    recipe.inputs = std::move(inputs);
    recipe.excavation = excavation;
    recipe.new_excavation = "drift";
    return add_recipe_part(stack, document, recipe);
  }
};

ParamValues values(std::initializer_list<std::pair<const char*, ParamValue>> list) {
  ParamValues v;
  for (const auto& [name, value] : list) v.set(name, value);
  return v;
}

// A 10 m square drift 10 m high: the contour extruded up, a floor face on
// the contour and a roof face on the roof outline. Triangles 2 m.
struct Box : Model3D {
  EntityId contour = kNoEntity, roof = kNoEntity, excavation = kNoEntity;
  Box() {
    contour = add_polyline_set(stack, document, "contour", parse_polyline("0 0 0\n10 0 0\n10 10 0\n0 10 0", true));
    roof = add_polyline_set(stack, document, "roof", parse_polyline("0 0 10\n10 0 10\n10 10 10\n0 10 10", true));
    excavation = part("adit.mesher.extrusion", {contour}, values({{"element_size", 2.0}, {"distance", 10.0}})).excavation;
    part(kFacerId, {contour}, values({{"element_size", 2.0}, {"rock_direction", std::string("left-hand")}}),
         excavation);
    part(kFacerId, {roof}, values({{"element_size", 2.0}}), excavation);
  }
};

}  // namespace

TEST_CASE("a part from a recipe is one undo step", "[modelling][recipe]") {
  Model3D m;
  const EntityId set =
      add_polyline_set(m.stack, m.document, "contour", parse_polyline("0 0 0\n10 0 0\n10 10 0\n0 10 0", true));
  const std::size_t entities = m.document.size();
  const CreatedPart created = m.part("adit.mesher.extrusion", {set}, values({{"distance", 25.0}}));
  CHECK(m.stack.undo_text() == "Extrude");
  CHECK(m.document.size() == entities + 2);
  const auto& part = std::get<SurfacePartData>(m.document.at(created.part).data);
  CHECK(part.plugin == "adit.mesher.extrusion");
  CHECK(part.excavation == created.excavation);
  CHECK(part.parameters.real("distance") == 25.0);
  CHECK(part.parameters.real("element_size") == 2.0);  // the plugin's default
  REQUIRE(part.inputs.size() == 1);
  CHECK(part.inputs[0].polyline_set == set);
  CHECK(std::get<ExcavationData>(m.document.at(created.excavation).data).parts == std::vector<EntityId>{created.part});
  CHECK(m.document.at(created.excavation).name == "drift");
  CHECK(m.document.at(created.part).name == "Extrude contour");

  m.stack.undo();
  CHECK(m.document.size() == entities);
  m.stack.redo();
  CHECK(m.document.contains(created.part));
  CHECK(m.document.contains(created.excavation));

  CHECK_THROWS_WITH(m.part("adit.mesher.extrusion", {}, {}), Catch::Matchers::Contains("select"));
  CHECK_THROWS_WITH(m.part("adit.mesher.extrusion", {created.part}, {}), Catch::Matchers::Contains("not a polyline set"));
  CHECK_THROWS_WITH(m.part("adit.mesher.extrusion", {set}, values({{"lenght", 1.0}})), Catch::Matchers::Contains("lenght"));
  CHECK(m.stack.undo_text() == "Extrude");  // nothing pushed by the refusals
}

TEST_CASE("the recipe follower builds, follows edits and undo", "[modelling][recipe][follower]") {
  Box box;
  REQUIRE(box.follower.pending());
  const int steps = box.stack.count();
  CHECK(box.follower.rebuild_pending(box.progress) == std::vector<EntityId>{box.excavation});
  CHECK(box.errors.empty());
  // Writing the mesh is no undo step and marks nothing again.
  CHECK(box.stack.count() == steps);
  CHECK_FALSE(box.follower.pending());

  const TriangleSurface first = box.mesh(box.excavation);
  CHECK(test::closed_and_oriented(first));
  // Flat faces tile the box exactly: volume 1000 m^3 to rounding.
  CHECK(test::signed_volume(first) == Approx(1000.0).epsilon(1e-9));

  // Moving a corner 0.36 m in plan: the roof face's outline still runs
  // within the builder's conform tolerance (a quarter of the 2 m element)
  // of the tube's top edge, so it takes the tube's nodes and the box stays
  // closed. The new prism's floor has area 102.5 m^2 (shoelace).
  move_vertex(box.stack, box.document, box.contour, 0, 2, {10.3, 10.2, 0});
  CHECK(box.follower.pending_excavations() == std::set<EntityId>{box.excavation});
  box.follower.rebuild_pending(box.progress);
  const TriangleSurface moved = box.mesh(box.excavation);
  CHECK(box.errors.empty());
  CHECK(moved.vertices != first.vertices);
  CHECK(test::closed_and_oriented(moved));
  CHECK(test::signed_volume(moved) == Approx(1025.0).epsilon(1e-9));

  box.stack.undo();
  box.follower.rebuild_pending(box.progress);
  CHECK(box.mesh(box.excavation).vertices == first.vertices);
  CHECK(box.mesh(box.excavation).triangles == first.triangles);
  box.stack.redo();
  box.follower.rebuild_pending(box.progress);
  CHECK(box.mesh(box.excavation).vertices == moved.vertices);

  // A part's parameter, and a part removed by undo, rebuild too.
  box.stack.undo();  // the move
  box.stack.undo();  // the roof face: the box is open now
  REQUIRE(box.follower.pending());
  box.follower.rebuild_pending(box.progress);
  CHECK_FALSE(test::closed_and_oriented(box.mesh(box.excavation)));
  CHECK(test::open_edge_count(box.mesh(box.excavation)) > 0);
  box.stack.redo();
  box.follower.rebuild_pending(box.progress);
  CHECK(box.mesh(box.excavation).triangles == first.triangles);
}

TEST_CASE("edits that do not touch a recipe rebuild nothing", "[modelling][follower]") {
  Box box;
  box.follower.rebuild_pending(box.progress);
  const EntityId other =
      add_polyline_set(box.stack, box.document, "sketch", parse_polyline("50 0 0\n60 0 0", false));
  move_vertex(box.stack, box.document, other, 0, 1, {61, 0, 0});
  box.stack.push(std::make_unique<RenameEntityCommand>(box.contour, "floor"));
  CHECK_FALSE(box.follower.pending());
  // Undoing the whole recipe away leaves nothing to build.
  while (box.stack.can_undo()) box.stack.undo();
  box.follower.rebuild_pending(box.progress);
  CHECK(box.document.size() == 0);
  CHECK(box.errors.empty());
}

TEST_CASE("a recipe that cannot mesh is reported and harms nothing else", "[modelling][follower]") {
  Box box;
  box.follower.rebuild_pending(box.progress);
  const TriangleSurface good = box.mesh(box.excavation);
  // Sections of 4 and 5 vertices: the skin mesher refuses to tile them.
  const EntityId sections =
      add_polyline_set(box.stack, box.document, "sections", parse_polyline("30 0 0\n40 0 0\n40 10 0\n30 10 0", true));
  add_polyline(box.stack, box.document, sections,
               parse_polyline("30 0 10\n40 0 10\n40 5 10\n40 10 10\n30 10 10", true));
  const CreatedPart stope = box.part("adit.mesher.skin", {sections}, values({{"match_sections", false}}));
  box.document.rename(stope.excavation, "stope");
  const std::size_t entities = box.document.size();
  box.follower.rebuild_pending(box.progress);
  REQUIRE(box.errors.size() == 1);
  CHECK_THAT(box.errors[0], Catch::Matchers::Contains("excavation 'stope'") &&
                                Catch::Matchers::Contains("Skin sections") && Catch::Matchers::Contains("adit.mesher.skin"));
  CHECK(box.mesh(stope.excavation).triangles.empty());
  CHECK(box.document.size() == entities);
  CHECK(box.mesh(box.excavation).triangles == good.triangles);

  // Matching the sections (a parameter edit) makes it build.
  box.stack.push(std::make_unique<SetParameterCommand>(stope.part, "match_sections", true));
  box.follower.rebuild_pending(box.progress);
  CHECK(box.errors.size() == 1);
  CHECK_FALSE(box.mesh(stope.excavation).triangles.empty());

  // A part whose input set was deleted: reported by name, not a crash.
  box.stack.push(std::make_unique<RemoveEntityCommand>(sections));
  box.follower.rebuild_pending(box.progress);
  REQUIRE(box.errors.size() == 2);
  CHECK_THAT(box.errors[1], Catch::Matchers::Contains("stope") && Catch::Matchers::Contains("no longer exists"));
}

TEST_CASE("a job made stale by a later edit writes nothing", "[modelling][follower]") {
  Box box;
  box.follower.rebuild_pending(box.progress);
  const TriangleSurface first = box.mesh(box.excavation);
  move_vertex(box.stack, box.document, box.contour, 0, 2, {10.3, 10.2, 0});
  std::vector<RecipeFollower::Job> jobs = box.follower.take_jobs();
  REQUIRE(jobs.size() == 1);
  CHECK_FALSE(box.follower.pending());
  // The job copies its inputs: the build does not need the document.
  ExcavationMesh built = RecipeFollower::run(jobs[0], plugin_meshers(), box.progress);
  box.stack.undo();  // meanwhile: the recipe changed again
  CHECK_FALSE(box.follower.finish(jobs[0], std::move(built)));
  CHECK(box.mesh(box.excavation).vertices == first.vertices);
  CHECK(box.follower.pending());
  box.follower.requeue(jobs[0]);  // stale: changes nothing
  CHECK(box.follower.pending_excavations() == std::set<EntityId>{box.excavation});
}

TEST_CASE("an extrusion with its ends closed is a closed opening in one step", "[modelling][recipe]") {
  // Counter-clockwise seen from above (extruded up) and clockwise (down):
  // either way the faces face the rock, so no part is reversed.
  const char* contours[] = {"0 0 0\n10 0 0\n10 10 0\n0 10 0", "0 0 0\n0 10 0\n10 10 0\n10 0 0"};
  for (const char* text : contours) {
    Model3D m;
    const EntityId contour = add_polyline_set(m.stack, m.document, "contour", parse_polyline(text, true));
    PartRecipe recipe;
    recipe.plugin = "adit.mesher.extrusion";
    recipe.parameter_descs = descs(recipe.plugin);
    recipe.overrides = values({{"element_size", 2.0}, {"distance", 10.0}});
    recipe.inputs = {contour};
    recipe.close_ends = true;
    const std::size_t before = m.document.size();
    const CreatedPart created = add_recipe_part(m.stack, m.document, recipe);
    CHECK(created.end_faces.size() == 2);
    CHECK(m.stack.undo_text() == "Extrude");
    CHECK(std::get<ExcavationData>(m.document.at(created.excavation).data).parts.size() == 3);
    // No copy of the contour: the faces take the extrusion's own ends.
    CHECK(m.document.ids(EntityKind::PolylineSet).size() == 1);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& face = std::get<SurfacePartData>(m.document.at(created.end_faces[k]).data);
      REQUIRE(face.inputs.size() == 1);
      CHECK(face.inputs[0].boundary_of == created.part);
      CHECK(face.inputs[0].end == (k == 0 ? BoundaryEnd::Near : BoundaryEnd::Far));
    }
    m.follower.rebuild_pending(m.progress);
    REQUIRE(m.errors.empty());
    const TriangleSurface first = m.mesh(created.excavation);
    CHECK(test::closed_and_oriented(first));
    CHECK(test::signed_volume(first) == Approx(1000.0).epsilon(1e-9));
    for (const std::string& info : m.infos) CHECK(info.find("reversed") == std::string::npos);

    // A corner moved 3 m out (1.5 elements; a far-end copy of the contour
    // would now miss the tube's top by more than the conform tolerance and
    // leave it open): still closed, with the new prism's volume, floor
    // (0,0) (10,0) (13,13) (0,10) of 130 m^2 (shoelace) times 10 m.
    move_vertex(m.stack, m.document, contour, 0, 2, {13, 13, 0});  // (10, 10) in both windings
    m.follower.rebuild_pending(m.progress);
    REQUIRE(m.errors.empty());
    CHECK(test::closed_and_oriented(m.mesh(created.excavation)));
    CHECK(test::signed_volume(m.mesh(created.excavation)) == Approx(1300.0).epsilon(1e-9));
    m.stack.undo();  // the move
    m.follower.rebuild_pending(m.progress);
    CHECK(m.mesh(created.excavation).vertices == first.vertices);

    // One undo step takes all of it away again.
    m.stack.undo();
    CHECK(m.document.size() == before);
  }

  // A ramp: the contour swept along a bent, climbing path closes on its
  // swept far end.
  {
    Model3D m;
    const EntityId contour =
        add_polyline_set(m.stack, m.document, "contour", parse_polyline("-2 0 0\n2 0 0\n2 0 3\n-2 0 3", true));
    const EntityId path = add_polyline_set(m.stack, m.document, "path",
                                           parse_polyline("0 0 0\n0 10 0\n2 17 0.5\n7 22 1\n14 24 1.5", false));
    PartRecipe recipe;
    recipe.plugin = "adit.mesher.extrusion";
    recipe.parameter_descs = descs(recipe.plugin);
    recipe.overrides = values({{"element_size", 1.0}});
    recipe.inputs = {contour, path};
    recipe.close_ends = true;
    const CreatedPart created = add_recipe_part(m.stack, m.document, recipe);
    m.follower.rebuild_pending(m.progress);
    REQUIRE(m.errors.empty());
    CHECK(test::closed_and_oriented(m.mesh(created.excavation)));
    CHECK(test::signed_volume(m.mesh(created.excavation)) > 0);
    // The path's end moved 4 m: the far face follows.
    move_vertex(m.stack, m.document, path, 0, 4, {14, 28, 2});
    m.follower.rebuild_pending(m.progress);
    REQUIRE(m.errors.empty());
    CHECK(test::closed_and_oriented(m.mesh(created.excavation)));
    // Without the extrusion the faces have no boundary: reported, no crash.
    m.stack.push(std::make_unique<RemoveEntityCommand>(created.part));
    m.follower.rebuild_pending(m.progress);
    REQUIRE(m.errors.size() == 1);
    CHECK_THAT(m.errors[0], Catch::Matchers::Contains("Face contour near end") &&
                                Catch::Matchers::Contains("no longer exists"));
  }

  Model3D m;
  const EntityId path = add_polyline_set(m.stack, m.document, "path", parse_polyline("0 0 0\n0 0 10", false));
  PartRecipe recipe;
  recipe.plugin = "adit.mesher.extrusion";
  recipe.parameter_descs = descs(recipe.plugin);
  recipe.inputs = {path};
  recipe.close_ends = true;
  CHECK_THROWS_WITH(add_recipe_part(m.stack, m.document, recipe), Catch::Matchers::Contains("closed contour"));
}
