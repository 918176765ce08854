#include "glyph_shapes.h"
#include "glyph_visualizer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace adit;

namespace {

Vec3 unit(Vec3 v) { return (1.0 / std::sqrt(dot(v, v))) * v; }
double length(Vec3 v) { return std::sqrt(dot(v, v)); }

// A grid whose every point holds the tensor 30 e1e1 + 20 e2e2 + 10 e3e3 for
// a rotated frame, and displacement u; the centre point is an opening.
struct Known {
  Vec3 e1 = unit({1, 1, 0}), e2 = unit({-1, 1, 1}), e3 = cross(e1, e2);
  Vec3 u{0.003, -0.004, 0.0};
  Grid3D grid;
  Known() {
    grid.name = "g";
    grid.dims = {3, 3, 3};
    grid.spacing = {2, 2, 2};
    Field stress{"stress", FieldKind::SymTensor, "MPa", {}};
    Field disp{"displacement", FieldKind::Vector, "m", {}};
    const Vec3 e[3] = {e1, e2, e3};
    const double s[3] = {30, 20, 10};
    auto component = [&](int p, int q) {
      double sum = 0;
      for (int n = 0; n < 3; ++n) {
        const double x[3] = {e[n].x, e[n].y, e[n].z};
        sum += s[n] * x[p] * x[q];
      }
      return sum;
    };
    for (std::size_t n = 0; n < grid.point_count(); ++n) {
      stress.values.insert(stress.values.end(), {component(0, 0), component(1, 1), component(2, 2), component(0, 1),
                                                 component(1, 2), component(2, 0)});
      disp.values.insert(disp.values.end(), {u.x, u.y, u.z});
    }
    grid.fields.set(stress);
    grid.fields.set(disp);
    grid.mask.assign(grid.point_count(), 0);
    grid.mask[grid.index(1, 1, 1)] = 1;
  }
};

RenderGeometry build(const Grid3D& g, const std::string& mode, double size) {
  VisualInput input;
  input.grids.push_back(g);
  ParamValues params;
  params.set("mode", mode);
  params.set("stride", 1LL);
  params.set("size", size);
  SilentProgress progress;
  return tensor_glyphs::GlyphVisualizer().build(input, params, progress);
}

void check_closed_outward(const RenderMesh& m) {
  // Outward: the divergence theorem gives a positive enclosed volume.
  double volume = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    volume += dot(m.positions[m.indices[t]], cross(m.positions[m.indices[t + 1]], m.positions[m.indices[t + 2]])) / 6;
  CHECK(volume > 0);
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const Vec3 n = cross(b - a, c - a);
    if (length(n) < 1e-12) continue;  // the apex triangles of cones
    // Face winding agrees with the stored vertex normals.
    REQUIRE(dot(n, m.normals[m.indices[t]]) > 0);
  }
}

}  // namespace

TEST_CASE("glyph shapes are outward-facing solids", "[glyphs]") {
  const RenderMesh plate = tensor_glyphs::unit_plate();
  check_closed_outward(plate);
  double volume = 0;
  for (std::size_t t = 0; t + 2 < plate.indices.size(); t += 3)
    volume += dot(plate.positions[plate.indices[t]],
                  cross(plate.positions[plate.indices[t + 1]], plate.positions[plate.indices[t + 2]])) / 6;
  CHECK(volume == Approx(1.0));
  check_closed_outward(tensor_glyphs::double_arrow());
  check_closed_outward(tensor_glyphs::single_arrow());
}

TEST_CASE("stress plates follow the principal axes of a known tensor", "[glyphs]") {
  const Known k;
  const RenderGeometry g = build(k.grid, "plates", 1.5);
  REQUIRE(g.glyph_sets.size() == 1);
  const auto& instances = g.glyph_sets[0].instances;
  REQUIRE(instances.size() == 26);  // 27 points, one inside the opening
  for (const GlyphInstance& glyph : instances) {
    // Long side along sigma1 (the largest stress: full size), short side
    // along sigma2 (2/3 of it), thin normal along sigma3.
    CHECK(std::abs(dot(unit(glyph.axes[0]), k.e1)) == Approx(1.0));
    CHECK(std::abs(dot(unit(glyph.axes[1]), k.e2)) == Approx(1.0));
    CHECK(std::abs(dot(unit(glyph.axes[2]), k.e3)) == Approx(1.0));
    CHECK(length(glyph.axes[0]) == Approx(1.5));
    CHECK(length(glyph.axes[1]) == Approx(1.0));
    CHECK(length(glyph.axes[2]) < 0.1 * length(glyph.axes[1]));
    CHECK(dot(cross(glyph.axes[0], glyph.axes[1]), glyph.axes[2]) > 0);  // right-handed
    CHECK(glyph.scalar == Approx(30));
    CHECK(!(glyph.origin == Vec3{2, 2, 2}));
  }
  CHECK(g.scalar_name == "sigma1");
}

TEST_CASE("stress arrows have an elliptical section along sigma2 and sigma3", "[glyphs]") {
  const Known k;
  const RenderGeometry g = build(k.grid, "arrows", 3.0);
  const auto& glyph = g.glyph_sets.at(0).instances.at(0);
  CHECK(std::abs(dot(unit(glyph.axes[0]), k.e1)) == Approx(1.0));
  CHECK(std::abs(dot(unit(glyph.axes[1]), k.e2)) == Approx(1.0));
  CHECK(std::abs(dot(unit(glyph.axes[2]), k.e3)) == Approx(1.0));
  // Section axes in the ratio sigma2 : sigma3 = 2 : 1.
  CHECK(length(glyph.axes[1]) / length(glyph.axes[2]) == Approx(2.0));
  CHECK(length(glyph.axes[0]) == Approx(3.0));
}

TEST_CASE("displacement arrows point along and scale with the displacement", "[glyphs]") {
  const Known k;
  const RenderGeometry g = build(k.grid, "displacement", 2.0);
  const auto& instances = g.glyph_sets.at(0).instances;
  REQUIRE(instances.size() == 26);
  for (const GlyphInstance& glyph : instances) {
    CHECK(dot(unit(glyph.axes[0]), unit(k.u)) == Approx(1.0));
    CHECK(length(glyph.axes[0]) == Approx(2.0));
    CHECK(glyph.scalar == Approx(0.005));
    CHECK(std::abs(dot(glyph.axes[1], glyph.axes[0])) < 1e-12);
  }
}

TEST_CASE("glyphs report bad input as adit::Error", "[glyphs]") {
  Known k;
  VisualInput input;
  input.grids.push_back(k.grid);
  ParamValues params;
  SilentProgress progress;
  params.set("mode", std::string("balls"));
  CHECK_THROWS_WITH(tensor_glyphs::GlyphVisualizer().build(input, params, progress), Catch::Contains("balls"));
  params.set("mode", std::string("plates"));
  params.set("field", std::string("displacement"));
  CHECK_THROWS_WITH(tensor_glyphs::GlyphVisualizer().build(input, params, progress), Catch::Contains("stress"));
  CHECK_THROWS_AS(tensor_glyphs::GlyphVisualizer().build(VisualInput{}, ParamValues{}, progress), Error);
}

TEST_CASE("glyphs prefer a volume grid and size themselves by a flat grid's own spacing", "[glyphs]") {
  Known known;
  Grid3D flat = known.grid;
  flat.name = "plan";
  flat.dims = {3, 9, 1};  // 27 points, like the 3 x 3 x 3 grid's fields
  flat.spacing = {0.25, 0.25, 1.0};  // the flat axis's spacing means nothing
  flat.mask.assign(flat.point_count(), 0);
  SilentProgress progress;
  ParamValues params;
  params.set("stride", 1LL);

  VisualInput input;
  input.grids = {flat, known.grid};
  const RenderGeometry volume = tensor_glyphs::GlyphVisualizer().build(input, params, progress);
  REQUIRE(volume.glyph_sets.size() == 1);
  CHECK(volume.glyph_sets[0].instances.size() == known.grid.point_count() - 1);  // the volume, less its opening

  input.grids = {flat};
  const RenderGeometry section = tensor_glyphs::GlyphVisualizer().build(input, params, progress);
  REQUIRE(section.glyph_sets.size() == 1);
  REQUIRE(section.glyph_sets[0].instances.size() == flat.point_count());
  // The largest glyph is 90% of the in-plane spacing, not of the flat axis's 1 m.
  double largest = 0;
  for (const auto& glyph : section.glyph_sets[0].instances)
    for (const Vec3& axis : glyph.axes) largest = std::max(largest, length(axis));
  CHECK(largest == Approx(0.9 * 0.25).epsilon(1e-9));
}
