// The meshing examples in assets/examples mesh to closed surfaces oriented
// into the rock with aspect ratio at most 3 (independent checks here, and
// host/meshcheck's full check, intersections included, when it is built).
#include "core/mesh/excavation_builder.h"
#include "core/model/model_file.h"
#include "core/plugins/plugin_registry.h"
#include "core/surface_writers/surface_writers.h"
#include "extrusion_mesher.h"
#include "mesh_invariants.h"
#include "quadtree_facer.h"
#include "skin_mesher.h"
#ifdef ADIT_HAVE_MESHCHECK
#include "meshcheck/mesh_check.h"
#endif

#include <catch2/catch.hpp>

using namespace adit;

namespace {

std::shared_ptr<const Mesher> linked_mesher(const std::string& id) {
  if (id == "adit.mesher.extrusion") return std::make_shared<extrusion::ExtrusionMesher>();
  if (id == "adit.mesher.skin") return std::make_shared<skin::SkinMesher>();
  if (id == "adit.mesher.quadtree_facer") return std::make_shared<facer::QuadtreeFacer>();
  throw Error("no mesher '" + id + "'");
}

core::ExcavationMesh build(const std::string& file, const core::MesherFactory& meshers = linked_mesher) {
  const core::Model model = core::load_model(std::string(ADIT_SOURCE_DIR) + "/assets/examples/" + file);
  REQUIRE(model.excavations.size() == 1);
  SilentProgress progress;
  return core::build_excavation(model, model.excavations[0], meshers, progress);
}

// Written for inspection when a check fails.
void keep_for_inspection(const TriangleSurface& s) {
  core::write_surface_file(std::string(ADIT_BINARY_DIR) + "/tests/failed_" + s.name + ".obj", {s});
}

void check_valid(const TriangleSurface& s, long genus) {
  const bool valid = test::closed_and_oriented(s) && !test::has_degenerate_triangle(s) && test::max_aspect_ratio(s) <= 3;
  if (!valid) keep_for_inspection(s);
  REQUIRE(test::indices_valid(s));
  CHECK(test::closed_and_oriented(s));
  CHECK(test::open_edge_count(s) == 0);
  // Closed orientable surface of genus g: V - E + F = 2 - 2g.
  CHECK(test::euler_characteristic(s) == 2 - 2 * genus);
  CHECK(test::signed_volume(s) > 0);
  CHECK_FALSE(test::has_degenerate_triangle(s));
  INFO(test::worst_triangle(s));
  CHECK(test::max_aspect_ratio(s) <= 3.0);
#ifdef ADIT_HAVE_MESHCHECK
  const core::MeshCheckReport report = core::check_mesh({s});
  CHECK(report.closed);
  CHECK(report.misoriented_surfaces.empty());
  CHECK(report.intersecting_pair_count == 0);
  CHECK(report.duplicate_count == 0);
  CHECK(report.valid());
#endif
}

}  // namespace

TEST_CASE("the ramped access tunnel meshes closed and outward", "[mesh][examples]") {
  const core::ExcavationMesh m = build("tunnel_ramp.adit");
  check_valid(m.surface, 0);
  CHECK(m.notes.empty());  // no part was built inside out  // the recipe's orientations were right
  CHECK(m.surface.triangles.size() < 5000);
  // Tunnel volume (Pappus: the section's centroid is centred across the
  // path): section area 5 x 3 + pi 2.5^2 / 2 = 24.82 m^2 times the path,
  // two 10 m landings and 3/4 turn of 30 m radius at 12 %: 30 (1.5 pi)
  // sqrt(1 + 0.0144) = 142.4 m. The roof resampled to five 1.5 m chords
  // holds 2.6 % less area; allow 4 %.
  const double expected = 24.82 * (20 + 142.4);
  CHECK(test::signed_volume(m.surface) == Approx(expected).epsilon(0.04));
}

TEST_CASE("the two-part stope meshes closed through its intersection face", "[mesh][examples]") {
  const core::ExcavationMesh m = build("stope.adit");
  check_valid(m.surface, 0);
  CHECK(m.notes.empty());  // no part was built inside out
  CHECK(m.surface.triangles.size() < 5000);
}

TEST_CASE("the powerhouse complex meshes to one closed surface of genus one", "[mesh][examples]") {
  const core::ExcavationMesh m = build("powerhouse.adit");
  // Machine cavern and transformer gallery joined by two busbar tunnels:
  // one handle.
  check_valid(m.surface, 1);
  CHECK(m.notes.empty());  // no part was built inside out
  CHECK(m.surface.triangles.size() < 8000);
}

TEST_CASE("building is deterministic", "[mesh][examples]") {
  const core::ExcavationMesh a = build("stope.adit"), b = build("stope.adit");
  CHECK(a.surface.triangles == b.surface.triangles);
  REQUIRE(a.surface.vertices.size() == b.surface.vertices.size());
  for (std::size_t i = 0; i < a.surface.vertices.size(); ++i) CHECK(a.surface.vertices[i] == b.surface.vertices[i]);
}

TEST_CASE("the meshers load as plugins and give the same mesh", "[mesh][examples][plugins]") {
  core::PluginRegistry registry({ADIT_BUILD_PLUGIN_DIR});
  registry.rescan();
  const core::MesherFactory from_plugins = [&](const std::string& id) -> std::shared_ptr<const Mesher> {
    return registry.create<Mesher>(id);
  };
  const core::ExcavationMesh plugin = build("tunnel_ramp.adit", from_plugins);
  const core::ExcavationMesh linked = build("tunnel_ramp.adit");
  CHECK(plugin.surface.triangles == linked.surface.triangles);
  CHECK(plugin.surface.vertices.size() == linked.surface.vertices.size());
}

TEST_CASE("a recipe error names the excavation and the part", "[mesh]") {
  core::Model model;
  core::ExcavationSpec ex;
  ex.name = "drift";
  core::RecipePart part;
  part.name = "tube";
  part.plugin = "adit.mesher.extrusion";
  core::PartInput in;
  in.polyline = Polyline{"c", "", {{0, 0, 0}, {1, 0, 0}}, true};  // no area
  part.inputs.push_back(in);
  ex.recipe.push_back(part);
  SilentProgress progress;
  CHECK_THROWS_WITH(core::build_excavation(model, ex, linked_mesher, progress),
                    Catch::Contains("excavation 'drift' part 1 'tube'"));
  ex.recipe[0].inputs[0].polyline.reset();
  ex.recipe[0].inputs[0].polyline_set = "missing";
  CHECK_THROWS_WITH(core::build_excavation(model, ex, linked_mesher, progress), Catch::Contains("'missing'"));
}
