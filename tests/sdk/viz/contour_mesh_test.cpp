#include <adit/viz/contour_mesh.h>
#include <adit/viz/scalar_source.h>
#include <adit/viz/stored_scalar.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

using namespace adit;

namespace {

// A square of n x n cells in the xy plane, value f at each vertex.
struct Sheet {
  std::vector<Vec3> positions;
  std::vector<double> values;
  std::vector<std::uint32_t> corners;
};

Sheet sheet(int n, double (*f)(double, double)) {
  Sheet s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      s.positions.push_back({double(i), double(j), 0});
      s.values.push_back(f(i, j));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = i + (n + 1) * j, b = a + 1, c = a + n + 2, d = a + n + 1;
      s.corners.insert(s.corners.end(), {a, b, c, a, c, d});
    }
  return s;
}

// Area per band (z-up triangles: signed area is the area). A piece lies in
// one band, so the mean of its corners' true values names it.
std::map<int, double> band_areas(const RenderMesh& m, const viz::ContourLevels& levels) {
  std::map<int, double> areas;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const double mean = (m.scalars[m.indices[t]] + m.scalars[m.indices[t + 1]] + m.scalars[m.indices[t + 2]]) / 3.0;
    areas[levels.band_of(mean)] += 0.5 * cross(b - a, c - a).z;
  }
  return areas;
}

}  // namespace

TEST_CASE("a banded mesh equals its triangles banded one by one, with shared vertices", "[scalars]") {
  const Sheet s = sheet(60, [](double x, double y) { return std::sin(0.05 * x) * std::cos(0.04 * y) + 0.005 * x; });
  const viz::ContourLevels levels(-1, 1.4, 9);
  const std::vector<Vec3> up{{0, 0, 1}};
  const viz::ScalarTriangles in{s.positions, up, s.values, s.corners.data(), s.corners.size() / 3};
  RenderMesh mesh, lines;
  viz::contour_triangles(in, levels, viz::ContourMode::Bands, mesh, &lines);

  // Independent result: every triangle split on its own (no sharing).
  RenderMesh one_by_one, lines_one_by_one;
  for (std::size_t t = 0; t < s.corners.size(); t += 3) {
    viz::ContourVertex corner[3];
    for (int c = 0; c < 3; ++c) corner[c] = {s.positions[s.corners[t + c]], up[0], s.values[s.corners[t + c]]};
    viz::append_banded_triangle(corner, levels, one_by_one);
    viz::append_contour_segments(corner, levels, lines_one_by_one);
  }
  // Same pieces: the same number of triangles and the same area in every
  // band, to rounding of sums of about 7000 areas (1e-9 relative).
  CHECK(mesh.indices.size() == one_by_one.indices.size());
  const auto shared_areas = band_areas(mesh, levels), own_areas = band_areas(one_by_one, levels);
  REQUIRE(shared_areas.size() == own_areas.size());
  for (const auto& [band, area] : own_areas) CHECK(shared_areas.at(band) == Approx(area).epsilon(1e-9));
  CHECK(lines.positions == lines_one_by_one.positions);
  // Shared: far fewer vertices than three per triangle, and each is unique
  // unless it borders two bands.
  CHECK(mesh.positions.size() < one_by_one.positions.size() / 2);
  REQUIRE(mesh.normals.size() == mesh.positions.size());
  REQUIRE(mesh.scalars.size() == mesh.positions.size());
  for (Vec3 n : mesh.normals) CHECK(n == Vec3{0, 0, 1});
  // Every vertex keeps the field's own value, never its band's middle:
  // shared ones the input value, split ones the interpolated one.
  std::map<std::pair<double, double>, double> input_value;
  for (std::size_t v = 0; v < s.positions.size(); ++v) input_value[{s.positions[v].x, s.positions[v].y}] = s.values[v];
  std::size_t at_input_vertices = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto it = input_value.find({mesh.positions[v].x, mesh.positions[v].y});
    if (it == input_value.end()) continue;
    ++at_input_vertices;
    REQUIRE(mesh.scalars[v] == static_cast<float>(it->second));
  }
  CHECK(at_input_vertices >= s.positions.size());
}

TEST_CASE("smooth mode keeps the mesh and skips triangles with a missing value", "[scalars]") {
  Sheet s = sheet(3, [](double x, double y) { return x + 10 * y; });
  s.values[5] = std::nan("");
  const std::vector<Vec3> up{{0, 0, 1}};
  const viz::ScalarTriangles in{s.positions, up, s.values, s.corners.data(), s.corners.size() / 3};
  const viz::ContourLevels levels(0, 33, 3);
  RenderMesh smooth, banded;
  viz::contour_triangles(in, levels, viz::ContourMode::Smooth, smooth, nullptr);
  viz::contour_triangles(in, levels, viz::ContourMode::Bands, banded, nullptr);
  CHECK(smooth.positions == s.positions);
  CHECK(smooth.scalars[7] == 13.0f);  // vertex 7 is (3, 1)
  // Vertex 5 = (1, 1) is a corner of 6 of the 18 triangles.
  CHECK(smooth.indices.size() == 3 * (18 - 6));
  for (std::uint32_t v : smooth.indices) CHECK(v != 5);
  CHECK(band_areas(banded, levels).size() == 3);
}

TEST_CASE("a stored derived scalar holds exactly what deriving gives", "[scalars]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> stress(-20, 60);
  FieldSet fields;
  Field tensor{"stress", FieldKind::SymTensor, "MPa", {}};
  for (int n = 0; n < 6 * 500; ++n) tensor.values.push_back(stress(rng));
  fields.set(tensor);
  FieldSet stored = fields;
  for (const char* name : {"sigma1", "max_shear", "stress.sigma3"}) {
    REQUIRE(viz::store_derived_scalar(stored, name, 500));
    const viz::ScalarSource derived = viz::ScalarSource::resolve(fields, name, 500, "test");
    const viz::ScalarSource read = viz::ScalarSource::resolve(stored, name, 500, "test");
    CHECK(read.unit() == "MPa");
    CHECK(stored.find(name)->kind == FieldKind::Scalar);
    for (std::size_t n = 0; n < 500; ++n) REQUIRE(read.at(n) == derived.at(n));  // bit for bit
  }
  // Names that are fields already, or nothing, change nothing.
  const std::size_t count = stored.fields.size();
  CHECK_FALSE(viz::store_derived_scalar(stored, "sigma1", 500));
  CHECK_FALSE(viz::store_derived_scalar(stored, "no_such_scalar", 500));
  CHECK_FALSE(viz::store_derived_scalar(stored, "sigma2", 499));  // wrong item count
  CHECK(stored.fields.size() == count);
}
