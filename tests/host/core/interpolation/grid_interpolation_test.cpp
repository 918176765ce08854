// interpolate_onto_grid evaluates the fitted interpolant at every node (an
// interpolant known in closed form, so each value is checked), reports
// progress and stops at Cancel; grid_around is the samples' box; the grid
// box text reads back what it wrote.
#include "core/interpolation/grid_interpolation.h"
#include "core/model/grid_text.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <atomic>

using namespace adit;
using namespace adit::core;

namespace {

// A host-side stand-in for a plugin: the plane through the samples' mean
// with slope `slope` per axis; it records what it was given.
class PlaneInterpolator final : public Interpolator {
 public:
  mutable std::size_t fitted_points = 0;
  mutable double offset = 0;
  std::string id() const override { return "test.plane"; }
  std::string name() const override { return "plane"; }
  std::string description() const override { return ""; }
  std::vector<ParamDesc> parameters() const override { return {}; }
  bool exact() const override { return false; }
  std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points,
                                   const std::vector<double>& values, const ParamValues& params,
                                   Progress&) const override {
    struct Plane final : Interpolant {
      double c;
      Vec3 g;
      double value(const Vec3& p) const override { return c + g.x * p.x + g.y * p.y + g.z * p.z; }
    };
    fitted_points = points.size();
    auto plane = std::make_unique<Plane>();
    plane->c = params.has("c") ? params.real("c") : values.front();
    plane->g = {1, -2, 0.5};
    offset = plane->c;
    return plane;
  }
};

class CountingProgress final : public Progress {
 public:
  int reports = 0, cancel_after = -1;
  void report(double fraction, const std::string&) override {
    CHECK(fraction >= 0);
    CHECK(fraction <= 1);
    ++reports;
  }
  bool cancelled() const override { return cancel_after >= 0 && reports >= cancel_after; }
};

}  // namespace

TEST_CASE("interpolate_onto_grid evaluates the interpolant at every node of the lattice",
          "[interpolation]") {
  PlaneInterpolator plane;
  ScatteredSamples samples{{{0, 0, 0}, {1, 1, 1}}, {7, 8}};
  GridSpec spec;
  spec.name = "out";
  spec.origin = {1e6, 2e6, -300};  // mine coordinates
  spec.size = {40, 30, 0};
  spec.cells = {4, 3, 0};
  ParamValues params;
  params.set("c", 5.0);
  CountingProgress progress;
  const GridInterpolation result =
      interpolate_onto_grid(plane, "test.plane", samples, params, spec, "vp", progress);
  CHECK(plane.fitted_points == 2);
  CHECK_FALSE(result.exact);
  const Grid3D& grid = result.grid;
  CHECK(grid.name == "out");
  CHECK(grid.dims == std::array<int, 3>{5, 4, 1});
  REQUIRE(grid.fields.fields.size() == 1);
  const Field& vp = grid.fields.fields[0];
  CHECK(vp.name == "vp");
  REQUIRE(vp.values.size() == 20);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) {
      const Vec3 p{1e6 + 10.0 * i, 2e6 + 10.0 * j, -300};
      CHECK(vp.values[grid.index(i, j, 0)] == 5 + p.x - 2 * p.y + 0.5 * p.z);
    }
  CHECK(progress.reports == 4);  // one a row
  CHECK(result.fit_seconds >= 0);
  CHECK(result.evaluate_seconds >= 0);
}

TEST_CASE("interpolate_onto_grid stops at Cancel", "[interpolation]") {
  PlaneInterpolator plane;
  ScatteredSamples samples{{{0, 0, 0}}, {1}};
  GridSpec spec;
  spec.size = {10, 10, 10};
  spec.cells = {10, 10, 10};
  CountingProgress progress;
  progress.cancel_after = 3;
  CHECK_THROWS_AS(interpolate_onto_grid(plane, "test.plane", samples, {}, spec, "v", progress),
                  Cancelled);
  CHECK(progress.reports == 3);
}

TEST_CASE("grid_around is the samples' box with cells along its longest side", "[interpolation]") {
  const GridSpec box = grid_around({{1e6, 5, 10}, {1e6 + 40, 25, 10}, {1e6 + 10, 5, 30}}, 32);
  CHECK(box.origin == Vec3{1e6, 5, 10});
  CHECK(box.size == Vec3{40, 20, 20});
  CHECK(box.cells == std::array<int, 3>{32, 16, 16});
  // All at one elevation: a plane of nodes, no cells along z.
  const GridSpec flat = grid_around({{0, 0, 7}, {10, 5, 7}, {3, 1, 7}}, 10);
  CHECK(flat.size == Vec3{10, 5, 0});
  CHECK(flat.cells == std::array<int, 3>{10, 5, 0});
  CHECK_THROWS_WITH(grid_around({}, 10), Catch::Contains("no point"));
}

TEST_CASE("a grid box reads from its text and back", "[interpolation]") {
  const GridSpec spec = parse_grid_box("100, 200.5,-50,20,0.1,0,10,3,0", "g", true, "--grid");
  CHECK(spec.name == "g");
  CHECK(spec.origin == Vec3{100, 200.5, -50});
  CHECK(spec.size == Vec3{20, 0.1, 0});
  CHECK(spec.cells == std::array<int, 3>{10, 3, 0});
  CHECK(grid_box_text(spec) == "100,200.5,-50,20,0.1,0,10,3,0");
  const GridSpec odd = parse_grid_box(
      grid_box_text(GridSpec{"", {1.0 / 3, 0, 0}, {2, 2, 2}, {1, 1, 1}}), "", true, "x");
  CHECK(odd.origin.x == 1.0 / 3);
  CHECK_THROWS_WITH(parse_grid_box("1,2,3", "", true, "interpolate --grid"),
                    Catch::StartsWith("interpolate --grid needs ORIGIN,SIZE,CELLS"));
  CHECK_THROWS_WITH(parse_grid_box("0,0,0,1,1,0,1,1,0", "", false, "--grid"),
                    Catch::Contains("each size must be > 0"));
  CHECK_THROWS_WITH(parse_grid_box("0,0,0,1,1,0,1,1,2", "", true, "--grid"),
                    Catch::Contains("size 0 needs 0 cells"));
  CHECK_THROWS_WITH(parse_grid_box("0,0,0,1,1,1,1000,1000,1000", "", true, "--grid"),
                    Catch::Contains("more than 2e8"));
}
