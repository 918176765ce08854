// Modelling in the App (no window): drawing on the work plane with clicks
// snapped to its grid, typed coordinates, Extrude / Face through the
// Geometry forms' actions, a vertex drag as one undo step after which the
// part re-meshes, undo giving the former mesh back, and scripts (the
// --script flag) whose errors name the line.
#include "gui/app.h"
#include "app_test_home.h"
#include "gui/script.h"

#include "core/modelling/polyline_commands.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

using namespace adit;
using namespace adit::gui;
namespace fs = std::filesystem;

namespace {

// Each test case its own home: CTest runs them in parallel.
fs::path modelling_home(const char* name) { return test::fresh_app_home(name); }
AppOptions quiet() { return test::quiet_options(); }

// Every directed edge once and its reverse once (independent of the
// builder's own checks).
bool closed_and_oriented(const TriangleSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.count({edge.second, edge.first}) == 0) return false;
  return !s.triangles.empty();
}

const TriangleSurface& mesh_of(const App& app, const std::string& excavation) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::Excavation, excavation);
  REQUIRE(id != core::kNoEntity);
  return std::get<core::ExcavationData>(app.document.at(id).data).mesh;
}

const Polyline& first_polyline(const App& app, const std::string& set) {
  const core::EntityId id = app.document.find_by_name(core::EntityKind::PolylineSet, set);
  REQUIRE(id != core::kNoEntity);
  return core::polyline_set(app.document, id).polylines.at(0);
}

// A frame, then the rebuild it started on the worker, written back.
void settle(App& app) {
  app.tick();
  app.worker.wait();
}

}  // namespace

TEST_CASE("drawing on the work plane: snapped clicks become one polyline set", "[gui][modelling]") {
  modelling_home("gui_modelling_draw");
  App app(quiet());
  WorkPlaneTool& tool = app.modelling.tool;
  tool.settings = {PlaneKind::Plan, 5.0, 2.0, true, {}, {0, 0, 1}};
  tool.name = "contour";
  tool.start();
  // Clicks from an oblique eye: each ray meets z = 5 near a 2 m grid node.
  const Vec3 eye{50, -40, 60};
  for (Vec3 target : {Vec3{0.4, 0.3, 5}, Vec3{9.7, 0.2, 5}, Vec3{10.2, 7.9, 5}, Vec3{0.1, 8.1, 5}})
    CHECK(tool.click(app.document.settings().axes, eye, target - eye));
  tool.click(app.document.settings().axes, eye, Vec3{0.1, 8.1, 5} - eye);  // a double click adds nothing
  CHECK_FALSE(tool.click(app.document.settings().axes, eye, {1, 0, 0}));  // parallel to the plane
  CHECK(tool.points().size() == 4);
  const core::EntityId set = tool.finish(app.undo_stack, app.document);
  CHECK_FALSE(tool.drawing());
  CHECK(app.undo_stack.count() == 1);
  const Polyline& drawn = first_polyline(app, "contour");
  CHECK(drawn.closed);
  CHECK(drawn.points == std::vector<Vec3>{{0, 0, 5}, {10, 0, 5}, {10, 8, 5}, {0, 8, 5}});
  app.undo();
  CHECK_FALSE(app.document.contains(set));

  // Too few points: refused, the drawing stays for more clicks.
  tool.start();
  tool.click(app.document.settings().axes, eye, Vec3{0, 0, 5} - eye);
  CHECK_THROWS_WITH(tool.finish(app.undo_stack, app.document), Catch::Matchers::Contains("at least 3"));
  CHECK(tool.drawing());
  tool.cancel();
  CHECK(tool.points().empty());

  // An inclined plane by point and normal: clicks land on it, on its grid.
  tool.settings = {PlaneKind::PointNormal, 0.0, 1.0, true, {100, 200, 50}, {0, -1, 1}};
  tool.start();
  CHECK(tool.click(app.document.settings().axes, {103.2, 150, 120}, {0, 0.3, -1}));
  const core::WorkPlane plane = work_plane(tool.settings, app.document.settings().axes);
  const Vec3 p = tool.points().at(0);
  CHECK(std::abs(dot(p - Vec3{100, 200, 50}, plane.normal())) < 1e-9);
  const auto st = plane.coordinates(p);
  CHECK(st[0] == Approx(std::round(st[0])).margin(1e-9));
  CHECK(st[1] == Approx(std::round(st[1])).margin(1e-9));
  tool.cancel();

  // Started from the polyline editor's Draw: the drawing joins that set.
  run_script_line(app, "polyline sketch open 0 0 5; 4 0 5");
  const core::EntityId sketch = app.document.find_by_name(core::EntityKind::PolylineSet, "sketch");
  tool.settings = {PlaneKind::Plan, 5.0, 2.0, true, {}, {0, 0, 1}};
  tool.closed = false;
  tool.start(sketch);
  tool.click(app.document.settings().axes, eye, Vec3{0, 4, 5} - eye);
  tool.click(app.document.settings().axes, eye, Vec3{4, 4, 5} - eye);
  CHECK(tool.finish(app.undo_stack, app.document) == sketch);
  CHECK(core::polyline_set(app.document, sketch).polylines.size() == 2);
  CHECK_FALSE(core::polyline_set(app.document, sketch).polylines[1].closed);
}

TEST_CASE("clicks near an existing vertex snap to it exactly, before the grid", "[gui][modelling]") {
  modelling_home("gui_modelling_snap");
  App app(quiet());
  WorkPlaneTool& tool = app.modelling.tool;
  tool.settings = {PlaneKind::Plan, 5.0, 2.0, true, {}, {0, 0, 1}};
  // A vertex off the grid and off the plane (a contour at another level).
  run_script_line(app, "polyline contour closed 3.3 1.7 7.25; 9 1 7.25; 6 6 7.25");
  const adit::Axes& axes = app.document.settings().axes;
  const Vec3 eye{3.3, 1.7, 60};  // looking straight down
  tool.vertex_snap_angle = 0.01;  // 0.53 m at the contour's depth
  tool.closed = true;
  tool.start();
  CHECK(tool.click(axes, eye, Vec3{3.5, 1.8, 5} - eye, &app.document));  // 0.22 m off the vertex
  CHECK(tool.points().back() == Vec3{3.3, 1.7, 7.25});
  CHECK(tool.click(axes, eye, Vec3{12.2, 0.1, 5} - eye, &app.document));  // nothing near: the grid
  CHECK(tool.points().back() == Vec3{12, 0, 5});
  CHECK(tool.click(axes, eye, Vec3{12.1, 8.1, 5} - eye, &app.document));
  // Back near the first point: exactly on it, which closes the polyline.
  CHECK(tool.click(axes, eye, Vec3{3.4, 1.9, 5} - eye, &app.document));
  CHECK(tool.points().back() == tool.points().front());
  tool.finish(app.undo_stack, app.document);
  const Polyline& drawn = first_polyline(app, "polyline");
  CHECK(drawn.points.size() == 3);
  CHECK(drawn.points.front() == Vec3{3.3, 1.7, 7.25});

  // Vertex snapping off: the grid only.
  tool.settings.snap_to_vertices = false;
  tool.start();
  tool.click(axes, eye, Vec3{3.5, 1.8, 5} - eye, &app.document);
  CHECK(tool.points().back() == Vec3{4, 2, 5});
  tool.cancel();
}

TEST_CASE("a dragged vertex stays in its polyline's plane whatever plane is set for drawing", "[gui][modelling]") {
  modelling_home("gui_modelling_drag");
  App app(quiet());
  run_script_line(app, "polyline contour closed 0 0 5; 10 0 5; 10 8 5; 0 8 5");
  const core::EntityId contour = app.document.find_by_name(core::EntityKind::PolylineSet, "contour");
  WorkPlaneTool& tool = app.modelling.tool;
  // The Draw window is set to a north-south section: a plan contour's
  // vertex still moves in plan, at its elevation, on the 1 m grid.
  tool.settings = {PlaneKind::NorthSouth, 0.0, 1.0, true, {}, {0, 0, 1}};
  tool.begin_drag({contour, 0, 2}, {10, 8, 5});
  tool.drag(app.undo_stack, app.document, {12.2, 9.1, 40}, {0, 0, -1});
  tool.end_drag(app.undo_stack);
  CHECK(first_polyline(app, "contour").points[2] == Vec3{12, 9, 5});

  // A twisted polyline has no plane of its own: the set orientation through
  // the vertex (here a plan at its elevation).
  run_script_line(app, "polyline twisted open 0 0 0; 10 0 0; 10 10 0; 0 10 3");
  const core::EntityId twisted = app.document.find_by_name(core::EntityKind::PolylineSet, "twisted");
  tool.settings = {PlaneKind::Plan, 0.0, 1.0, true, {}, {0, 0, 1}};
  tool.begin_drag({twisted, 0, 3}, {0, 10, 3});
  tool.drag(app.undo_stack, app.document, {-2.2, 11.1, 40}, {0, 0, -1});
  tool.end_drag(app.undo_stack);
  CHECK(first_polyline(app, "twisted").points[3] == Vec3{-2, 11, 3});
}

TEST_CASE("typed coordinates: a bad line is named and nothing is added", "[gui][modelling]") {
  modelling_home("gui_modelling_typed");
  App app(quiet());
  app.modelling.typed.text = "0 0 0\n10 zero 0\n10 10 0\n";
  CHECK(app.modelling.add_typed_polyline() == core::kNoEntity);
  CHECK_THAT(app.modelling.typed.error, Catch::Matchers::Contains("line 2") && Catch::Matchers::Contains("zero"));
  CHECK(app.document.size() == 0);
  app.modelling.typed.text = "0 0 0\n10 0 0\n10 10 0\n";
  CHECK(app.modelling.add_typed_polyline() != core::kNoEntity);
  CHECK(app.modelling.typed.error.empty());
}

TEST_CASE("a part re-meshes when its polyline is dragged and undo restores the mesh", "[gui][modelling]") {
  modelling_home("gui_modelling_remesh");
  App app(quiet());
  REQUIRE(app.registry.find("adit.mesher.extrusion"));
  for (const char* line : {"polyline contour closed 0 0 0; 10 0 0; 10 10 0; 0 10 0",
                           "polyline roof closed 0 0 10; 10 0 10; 10 10 10; 0 10 10",
                           "extrude contour new drift open-ends element_size=2 distance=10",
                           "face contour into drift element_size=2 rock_direction=left-hand",
                           "face roof into drift element_size=2"})
    run_script_line(app, line);
  CHECK(app.undo_stack.undo_text() == "Face");
  settle(app);
  const TriangleSurface first = mesh_of(app, "drift");
  REQUIRE(closed_and_oriented(first));
  const int steps = app.undo_stack.count();

  // Drag corner 3 (10, 10, 0) on the plan through it, by rays from above:
  // the mesh waits for the end of the drag, which is one undo step.
  WorkPlaneTool& tool = app.modelling.tool;
  tool.settings = {PlaneKind::Plan, 0.0, 0.1, true, {}, {0, 0, 1}};
  const core::EntityId contour = app.document.find_by_name(core::EntityKind::PolylineSet, "contour");
  tool.begin_drag({contour, 0, 2}, {10, 10, 0});
  for (double d : {0.05, 0.12, 0.2, 0.3}) {
    tool.drag(app.undo_stack, app.document, {10 + d, 10 + d, 100}, {0, 0, -1});
    settle(app);
    CHECK_FALSE(app.worker.busy());
    CHECK(mesh_of(app, "drift").vertices == first.vertices);
  }
  tool.end_drag(app.undo_stack);
  CHECK(app.undo_stack.count() == steps + 1);
  CHECK(first_polyline(app, "contour").points[2] == Vec3{10.3, 10.3, 0});
  app.tick();
  CHECK(app.worker.busy());  // the rebuild runs on the worker
  app.worker.wait();
  const TriangleSurface moved = mesh_of(app, "drift");
  CHECK(moved.vertices != first.vertices);
  // Within the roof face's conform tolerance (0.5 m): still closed.
  CHECK(closed_and_oriented(moved));

  app.undo();
  settle(app);
  CHECK(mesh_of(app, "drift").vertices == first.vertices);
  CHECK(mesh_of(app, "drift").triangles == first.triangles);
  app.redo();
  settle(app);
  CHECK(mesh_of(app, "drift").vertices == moved.vertices);
  CHECK_FALSE(app.modelling.rebuild_pending());

  // A rebuild cancelled on the worker is not lost: the next frame starts it again.
  app.undo();
  app.tick();
  REQUIRE(app.worker.busy());
  app.worker.cancel();
  app.worker.wait();
  CHECK(mesh_of(app, "drift").vertices == moved.vertices);
  settle(app);
  CHECK(mesh_of(app, "drift").vertices == first.vertices);

  // Saved and opened again: the model file keeps the recipe, and opening
  // builds the same mesh (no rebuild needed afterwards).
  const fs::path file = fs::path(ADIT_BINARY_DIR) / "tests" / "gui_modelling_remesh" / "drift.adit";
  app.save_as(file.string());
  App reopened(quiet());
  reopened.open(file.string());
  reopened.worker.wait();
  CHECK_FALSE(reopened.modelling.rebuild_pending());
  reopened.tick();
  CHECK_FALSE(reopened.worker.busy());
  CHECK(mesh_of(reopened, "drift").triangles == first.triangles);
  CHECK(mesh_of(reopened, "drift").vertices == first.vertices);
}

TEST_CASE("a failing recipe goes to the log and scripts name the bad line", "[gui][modelling]") {
  const fs::path home = modelling_home("gui_modelling_recipe");
  App app(quiet());
  run_script_line(app, "polyline s closed 0 0 0; 10 0 0; 10 10 0; 0 10 0");
  run_script_line(app, "polyline s2 closed 0 0 10; 10 0 10; 10 5 10; 10 10 10; 0 10 10");
  // Two sections of 4 and 5 vertices, not matched: the skin mesher refuses.
  run_script_line(app, "skin s,s2 new stope match_sections=false");
  settle(app);
  bool reported = false;
  for (const LogLine& line : app.log.lines())
    reported |= line.level == LogLevel::Error && line.text.find("excavation 'stope'") != std::string::npos;
  CHECK(reported);
  CHECK(mesh_of(app, "stope").triangles.empty());
  CHECK(app.document.size() == 4);  // two sets, the excavation and its part

  const fs::path script = home / "bad.script";
  std::ofstream(script) << "# a comment\nplane plan 0 1\nmove-vertex s 1 9 0 0 0\n";
  CHECK_THROWS_WITH(run_script(app, script.string()),
                    Catch::Matchers::Contains("bad.script:3") && Catch::Matchers::Contains("vertex 9"));
  CHECK_THROWS_WITH(run_script_line(app, "extrude nothing"), Catch::Matchers::Contains("no polyline set named 'nothing'"));
  CHECK_THROWS_WITH(run_script_line(app, "fly away"), Catch::Matchers::Contains("unknown action 'fly'"));
}

TEST_CASE("File > Import of a DXF gives a polyline set the modelling tools edit", "[gui][modelling]") {
  const fs::path home = modelling_home("gui_modelling_dxf");
  App app(quiet());
  // A closed LWPOLYLINE, a 12 m by 8 m tunnel contour in plan.
  const fs::path dxf = home / "contour.dxf";
  std::ofstream(dxf) << "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\ncontours\n90\n4\n70\n1\n"
                        "10\n0.0\n20\n0.0\n10\n12.0\n20\n0.0\n10\n12.0\n20\n8.0\n10\n0.0\n20\n8.0\n"
                        "0\nENDSEC\n0\nEOF\n";
  app.import(dxf.string());
  app.worker.wait();
  app.tick();
  const core::EntityId set = app.document.find_by_name(core::EntityKind::PolylineSet, "contour polylines");
  REQUIRE(set != core::kNoEntity);
  REQUIRE(core::polyline_set(app.document, set).polylines.size() == 1);
  CHECK(core::polyline_set(app.document, set).polylines[0].closed);
  core::insert_vertex(app.undo_stack, app.document, set, 0, 1);
  CHECK(core::polyline_set(app.document, set).polylines[0].points[2] == Vec3{12, 4, 0});
  run_script_line(app, "extrude \"contour polylines\" new tunnel distance=20 element_size=2");
  settle(app);
  CHECK(mesh_of(app, "tunnel").triangles.size() > 0);
  app.undo();  // the extrusion
  app.undo();  // the inserted vertex
  app.undo();  // the import
  CHECK(app.document.size() == 0);
}
