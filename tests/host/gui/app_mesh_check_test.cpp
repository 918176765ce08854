// Geometry > Check meshes in the App (no window): the check runs on the
// worker over every excavation, lists its defect rows, a row frames the
// camera on the defect, an edit marks the results stale, Reorient normals
// is one undo step (a surface file's fix is written beside it).
#include "gui/app.h"
#include "app_test_home.h"

#include "core/document/commands.h"
#include "render/shapes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

fs::path fresh_home(const char* name) { return test::fresh_app_home(name); }
AppOptions quiet() { return test::quiet_options(); }

// with_holes: one triangle gone from the top face and one from the bottom
// (they share no node): two holes of three open edges each.
core::ExcavationData box_excavation(Vec3 lo, Vec3 hi, bool with_holes) {
  core::ExcavationData data;
  data.mesh = render::box_surface(lo, hi);
  if (with_holes) {
    data.mesh.triangles.erase(data.mesh.triangles.begin() + 3);
    data.mesh.triangles.erase(data.mesh.triangles.begin());
  }
  return data;
}

std::size_t rows_of(const App& app, core::DefectKind kind) {
  const auto& rows = app.mesh_check.defects.rows;
  return std::size_t(std::count_if(rows.begin(), rows.end(), [&](const core::Defect& d) { return d.kind == kind; }));
}

bool logged(const App& app, const std::string& text) {
  for (const LogLine& line : app.log.lines())
    if (line.text.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("Check meshes lists each defect, and a row frames the camera on it", "[gui][check]") {
  fresh_home("gui_check_defects");
  App app(quiet());
  app.document.add("stope", box_excavation({0, 0, 0}, {20, 10, 8}, true));
  app.document.add("pillar", box_excavation({100, 0, 0}, {104, 4, 4}, false));
  app.undo_stack.clear();

  app.run_mesh_check();
  app.worker.wait();
  REQUIRE(app.mesh_check.ran);
  CHECK_FALSE(app.mesh_check.stale);
  CHECK(app.mesh_check.panel_open);
  CHECK(app.mesh_check.report.surface_count == 2);
  CHECK(app.mesh_check.report.open_edge_count == 6);
  CHECK(rows_of(app, core::DefectKind::OpenEdge) == 2);  // one row per hole
  CHECK(app.mesh_check.defects.rows.size() == 2);        // the pillar is sound
  CHECK(app.mesh_check.defects.rows[0].text.find("'stope' has a hole: 3 open edges around nodes ") == 0);
  CHECK(logged(app, "mesh check: 2 open boundaries of 6 open edges"));

  // Selecting a row puts the camera's target on the defect (no window: the
  // scene origin is 0, so model and scene coordinates agree) and closer
  // than the whole model's fit.
  for (std::size_t row = 0; row < 2; ++row) {
    app.select_defect(row);
    const core::Defect& d = app.mesh_check.defects.rows[row];
    const Vec3 target = app.viewport.target();
    // float camera: a few ulps of 20 m
    CHECK(norm(target - d.location) < 1e-4);
    CHECK(app.mesh_check.selected == row);
    CHECK(app.viewport.camera_distance() > float(d.radius));
    CHECK(app.viewport.camera_distance() < 20.0f * float(d.radius));
  }
  app.select_defect(99);  // out of range: nothing happens
  CHECK(app.mesh_check.selected == std::size_t(1));
}

TEST_CASE("results go stale when an excavation changes, not for other edits", "[gui][check]") {
  fresh_home("gui_check_stale");
  App app(quiet());
  const core::EntityId stope = app.document.add("stope", box_excavation({0, 0, 0}, {20, 10, 8}, true));
  app.run_mesh_check();
  app.worker.wait();
  REQUIRE(app.mesh_check.ran);
  CHECK_FALSE(app.mesh_check.stale);

  Polyline line;
  line.points = {{0, 0, 0}, {1, 0, 0}};
  app.undo_stack.push(std::make_unique<core::AddEntityCommand>("lines", core::PolylineSetData{{line}}));
  CHECK_FALSE(app.mesh_check.stale);

  // Filling the hole: the edit makes the results stale; a new check is
  // fresh and finds nothing.
  app.undo_stack.push(std::make_unique<core::SetEntityDataCommand>(stope, box_excavation({0, 0, 0}, {20, 10, 8}, false)));
  CHECK(app.mesh_check.stale);
  app.run_mesh_check();
  app.worker.wait();
  CHECK_FALSE(app.mesh_check.stale);
  CHECK(app.mesh_check.report.valid());
  CHECK(app.mesh_check.defects.rows.empty());

  // A new document forgets the check.
  app.new_document();
  CHECK_FALSE(app.mesh_check.ran);
  CHECK(app.mesh_check.defects.rows.empty());
}

TEST_CASE("an empty document has nothing to check", "[gui][check]") {
  fresh_home("gui_check_empty");
  App app(quiet());
  app.run_mesh_check();
  app.worker.wait();
  CHECK_FALSE(app.mesh_check.ran);
  CHECK(logged(app, "no excavation mesh"));
}

TEST_CASE("Reorient normals writes a surface file's fix beside it, as one undo step", "[gui][check]") {
  const fs::path home = fresh_home("gui_check_reorient_file");
  // A copy of the test model, so the fixed file is written in the build tree.
  const fs::path source = fs::path(ADIT_SOURCE_DIR) / "tests" / "host" / "gui";
  for (const char* name : {"mesh_defects.adit", "mesh_defects_stope.obj", "mesh_defects_drift.obj"})
    fs::copy_file(source / name, home / name, fs::copy_options::overwrite_existing);
  App app(quiet());
  app.open((home / "mesh_defects.adit").string());
  app.worker.wait();
  const core::EntityId drift = app.document.find_by_name(core::EntityKind::Excavation, "drift");
  REQUIRE(drift != core::kNoEntity);  // imported by surface_io, built with the tests
  app.run_mesh_check();
  app.worker.wait();
  REQUIRE(app.mesh_check.ran);
  const core::MeshCheckReport& before = app.mesh_check.report;
  REQUIRE(before.misoriented_surfaces.size() == 1);
  CHECK(app.mesh_check.surfaces[before.misoriented_surfaces[0]].name == "drift");
  CHECK(before.intersecting_pair_count > 0);  // the drift goes through the stope's wall
  CHECK(before.open_edge_count == 3);
  CHECK(rows_of(app, core::DefectKind::AspectRatio) == 8);  // the drift's 30 x 4 m faces

  const std::string original = std::get<core::ExcavationData>(app.document.at(drift).data).surface_file;
  CHECK(app.reorient_normals() == 12);  // every triangle of the drift
  app.worker.wait();                    // the check runs again
  const auto& fixed = std::get<core::ExcavationData>(app.document.at(drift).data);
  CHECK(fixed.surface_file == (home / "mesh_defects_drift-reoriented.obj").string());
  CHECK(fs::exists(fixed.surface_file));
  CHECK(app.mesh_check.report.misoriented_surfaces.empty());
  CHECK_FALSE(app.mesh_check.stale);
  CHECK(logged(app, "reoriented 12 triangles of 'drift': wrote "));
  CHECK(app.undo_stack.undo_text() == "Reorient normals");

  // Undo: the original file and winding again; the check is stale.
  app.undo();
  const auto& back = std::get<core::ExcavationData>(app.document.at(drift).data);
  CHECK(back.surface_file == original);
  CHECK(app.mesh_check.stale);
  app.run_mesh_check();
  app.worker.wait();
  CHECK(app.mesh_check.report.misoriented_surfaces.size() == 1);
}

TEST_CASE("a mesh without a file is reoriented in the document only, and says so", "[gui][check]") {
  fresh_home("gui_check_reorient_document");
  App app(quiet());
  core::ExcavationData inward = box_excavation({0, 0, 0}, {4, 4, 4}, false);
  for (Triangle& t : inward.mesh.triangles) std::swap(t[1], t[2]);
  const core::EntityId id = app.document.add("chamber", inward);
  app.run_mesh_check();
  app.worker.wait();
  REQUIRE(app.mesh_check.report.misoriented_surfaces.size() == 1);
  CHECK(app.reorient_normals() == 12);
  app.worker.wait();
  CHECK(app.mesh_check.report.valid());
  CHECK(std::get<core::ExcavationData>(app.document.at(id).data).surface_file.empty());
  CHECK(logged(app, "the fix is in this session's mesh only"));
  // Nothing left to reorient.
  CHECK(app.reorient_normals() == 0);
}
