// Faces on an earlier part's open boundary ({"boundary_of": PART}): an
// extrusion closed by faces on its own near and far ends is a closed,
// outward box of volume area x length, and stays closed when its contour
// moves by more than an element (the far face follows; a copy of the
// contour would not); a ramp swept along a bent 3D path closes the same
// way; references to no earlier part or to a closed part are refused with
// the excavation, the part and the key.
#include "core/mesh/excavation_builder.h"
#include "extrusion_mesher.h"
#include "mesh_invariants.h"
#include "quadtree_facer.h"
#ifdef ADIT_HAVE_MESHCHECK
#include "meshcheck/mesh_check.h"
#endif

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;

namespace {

// A closed tetrahedron: a part with no open boundary.
class TetrahedronMesher : public Mesher {
 public:
  std::string id() const override { return "test.tetrahedron"; }
  std::string name() const override { return "tetrahedron"; }
  std::string description() const override { return "a closed tetrahedron"; }
  std::vector<ParamDesc> parameters() const override { return {}; }
  TriangleSurface mesh(const std::vector<Polyline>&, const ParamValues&, Progress&) const override {
    TriangleSurface s;
    s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    s.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    return s;
  }
};

std::shared_ptr<const Mesher> linked_mesher(const std::string& id) {
  if (id == "adit.mesher.extrusion") return std::make_shared<extrusion::ExtrusionMesher>();
  if (id == "adit.mesher.quadtree_facer") return std::make_shared<facer::QuadtreeFacer>();
  if (id == "test.tetrahedron") return std::make_shared<TetrahedronMesher>();
  throw Error("no mesher '" + id + "'");
}

core::PartInput boundary(const std::string& part, core::BoundaryEnd end) {
  core::PartInput in;
  in.boundary_of = core::BoundaryRef{part, end};
  return in;
}

core::PartInput set_input(const std::string& set) {
  core::PartInput in;
  in.polyline_set = set;
  return in;
}

// "tube": the set "contour" extruded by `distance` (or along "path"),
// then faces on the tube's near and far ends, both right-hand.
core::ExcavationSpec closed_tube(bool along_path, double element_size) {
  core::ExcavationSpec ex;
  ex.name = "drift";
  core::RecipePart tube;
  tube.name = "tube";
  tube.plugin = "adit.mesher.extrusion";
  tube.parameters.set("element_size", element_size);
  tube.parameters.set("distance", 10.0);
  tube.inputs.push_back(set_input("contour"));
  if (along_path) tube.inputs.push_back(set_input("path"));
  ex.recipe.push_back(tube);
  for (core::BoundaryEnd end : {core::BoundaryEnd::Near, core::BoundaryEnd::Far}) {
    core::RecipePart face;
    face.name = std::string(core::boundary_end_name(end)) + " face";
    face.plugin = "adit.mesher.quadtree_facer";
    face.parameters.set("element_size", element_size);
    face.inputs.push_back(boundary("tube", end));
    ex.recipe.push_back(face);
  }
  return ex;
}

core::Model with_contour(std::vector<Vec3> points) {
  core::Model model;
  model.polyline_sets.push_back({"contour", {Polyline{"contour", "drift", std::move(points), true}}});
  return model;
}

core::ExcavationMesh build(const core::Model& model, const core::ExcavationSpec& ex) {
  SilentProgress progress;
  return core::build_excavation(model, ex, linked_mesher, progress);
}

void check_closed_outward(const core::ExcavationMesh& m) {
  const TriangleSurface& s = m.surface;
  REQUIRE(test::indices_valid(s));
  CHECK(test::closed_and_oriented(s));
  CHECK(test::open_edge_count(s) == 0);
  CHECK(test::euler_characteristic(s) == 2);  // a sphere's
  CHECK(test::signed_volume(s) > 0);
  CHECK_FALSE(test::has_degenerate_triangle(s));
  // The faces continue the tube's outward orientation: nothing reversed.
  CHECK(m.notes.empty());
#ifdef ADIT_HAVE_MESHCHECK
  const core::MeshCheckReport report = core::check_mesh({s});
  CHECK(report.closed);
  CHECK(report.misoriented_surfaces.empty());
  CHECK(report.intersecting_pair_count == 0);
  CHECK(report.valid());
#endif
}

}  // namespace

TEST_CASE("faces on an extrusion's own ends close it, and follow a moved contour", "[mesh][boundary_of]") {
  // Both windings of the square: the extrusion faces outward either way,
  // and so do faces continuing it.
  const std::vector<std::vector<Vec3>> squares = {{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}},
                                                  {{0, 0, 0}, {0, 10, 0}, {10, 10, 0}, {10, 0, 0}}};
  for (const auto& square : squares) {
    const core::ExcavationMesh box = build(with_contour(square), closed_tube(false, 2.0));
    check_closed_outward(box);
    // Plane faces tile the prism exactly: 100 m^2 x 10 m to rounding.
    CHECK(test::signed_volume(box.surface) == Approx(1000.0).epsilon(1e-9));
  }

  // A corner moved 3 m out in plan (1.5 elements): a far face drawn as a
  // copy of the old contour would now miss the tube's top edge by 3 m,
  // beyond the builder's conform tolerance of a quarter element, and leave
  // the mesh open. On the tube's boundary it is closed, with the new
  // prism's volume: floor (0,0) (10,0) (13,13) (0,10) has area 130 m^2
  // (shoelace: (10 x 13 + 13 x 10) / 2), times 10 m.
  const core::ExcavationMesh moved =
      build(with_contour({{0, 0, 0}, {10, 0, 0}, {13, 13, 0}, {0, 10, 0}}), closed_tube(false, 2.0));
  check_closed_outward(moved);
  CHECK(test::signed_volume(moved.surface) == Approx(1300.0).epsilon(1e-9));

  // The old way for contrast: the far face on a copy of the first contour.
  core::Model copied = with_contour({{0, 0, 0}, {10, 0, 0}, {13, 13, 0}, {0, 10, 0}});
  copied.polyline_sets.push_back(
      {"far copy", {Polyline{"far copy", "drift", {{0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}}, true}}});
  core::ExcavationSpec ex = closed_tube(false, 2.0);
  ex.recipe[2].inputs[0] = set_input("far copy");
  CHECK_FALSE(test::closed_and_oriented(build(copied, ex).surface));
}

TEST_CASE("a ramp along a bent 3D path closes on its swept far end", "[mesh][boundary_of]") {
  // A 4 x 3 m section drawn square to the path start (x-z plane at y = 0),
  // the path running 10 m north, then turning east while climbing: the far
  // end is the contour swept and turned, which no copy could follow.
  core::Model model = with_contour({{-2, 0, 0}, {2, 0, 0}, {2, 0, 3}, {-2, 0, 3}});
  std::vector<Vec3> path = {{0, 0, 0}, {0, 10, 0}};
  for (int k = 1; k <= 6; ++k) {
    const double a = k * 3.14159265358979 / 12;  // a quarter turn of 15 m radius
    path.push_back({15 - 15 * std::cos(a), 10 + 15 * std::sin(a), 0.1 * 15 * a});
  }
  model.polyline_sets.push_back({"path", {Polyline{"path", "drift", path, false}}});
  const core::ExcavationMesh ramp = build(model, closed_tube(true, 1.0));
  check_closed_outward(ramp);
  // Pappus bound: section 12 m^2 times the path length (10 m plus a
  // quarter turn of 15 m radius climbing 10 %: 23.6 x 1.005 = 23.7 m),
  // the bend's chords shortening it a little; within 5 %.
  CHECK(test::signed_volume(ramp.surface) == Approx(12.0 * (10 + 23.7)).epsilon(0.05));
}

TEST_CASE("boundary references to no earlier open part are refused by name", "[mesh][boundary_of]") {
  const core::Model model = with_contour({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}});
  core::ExcavationSpec ex = closed_tube(false, 2.0);
  ex.recipe[2].inputs[0].boundary_of->part = "tubes";
  CHECK_THROWS_WITH(build(model, ex), Catch::Contains("excavation 'drift' part 3 'far face'") &&
                                          Catch::Contains("\"boundary_of\": \"tubes\"") &&
                                          Catch::Contains("no part of this name"));

  // The first face closing the second, which comes after it.
  ex = closed_tube(false, 2.0);
  ex.recipe[1].inputs[0].boundary_of->part = "far face";
  CHECK_THROWS_WITH(build(model, ex), Catch::Contains("part 2 'near face'") &&
                                          Catch::Contains("\"boundary_of\": \"far face\"") &&
                                          Catch::Contains("not before this one"));

  // A part that is closed already has no boundary to face.
  ex = closed_tube(false, 2.0);
  ex.recipe[0].plugin = "test.tetrahedron";
  CHECK_THROWS_WITH(build(model, ex), Catch::Contains("part 2 'near face'") &&
                                          Catch::Contains("\"boundary_of\": \"tube\"") &&
                                          Catch::Contains("no open boundary"));
}
