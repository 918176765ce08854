// `adit interpolate` end to end: samples at grid nodes come back at those
// nodes of the written .vti (exact interpolators), a linear field fills the
// grid, parameters pass through, and bad input is refused with the line.
#include "run_adit.h"

#include "core/io/vtk_reader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;
using adit::test::run_adit;

namespace {

struct Sample {
  int i, j, k;
  double value;
};

// 120 distinct nodes of the 11^3 lattice of spacing 2 m from (100, 200, -50).
std::vector<Sample> node_samples(double (*field)(double, double, double)) {
  std::vector<Sample> samples;
  std::set<int> taken;
  unsigned state = 7;
  while (samples.size() < 120) {
    state = state * 1103515245u + 12345u;
    const int n = static_cast<int>((state >> 8) % 1331u);
    if (!taken.insert(n).second) continue;
    const int i = n % 11, j = (n / 11) % 11, k = n / 121;
    samples.push_back({i, j, k, field(100 + 2.0 * i, 200 + 2.0 * j, -50 + 2.0 * k)});
  }
  return samples;
}

double wavy(double x, double y, double z) { return std::sin(x / 4) * std::cos(y / 5) + 0.1 * z; }
double linear(double x, double y, double z) { return 1.5 + 0.2 * x - 0.1 * y + 0.05 * z; }

fs::path write_csv(const std::string& name, const std::vector<Sample>& samples) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream out(path);
  out << "id,x,y,z,velocity\n# a comment line\n";
  int id = 0;
  for (const Sample& s : samples) {
    char line[200];
    std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%.17g\n", id++, 100 + 2.0 * s.i, 200 + 2.0 * s.j,
                  -50 + 2.0 * s.k, s.value);
    out << line;
  }
  return path;
}

const std::string kGrid = "--grid 100,200,-50,20,20,20,10,10,10";

}  // namespace

TEST_CASE("adit interpolate writes a .vti whose values at the sample nodes are the samples") {
  const std::vector<Sample> samples = node_samples(wavy);
  const fs::path csv = write_csv("adit-interpolate-wavy.csv", samples);
  const fs::path out = fs::temp_directory_path() / "adit-interpolate-wavy.vti";
  fs::remove(out);
  const auto run = run_adit("interpolate '" + csv.string() + "' --field velocity --plugin " +
                            "adit.interpolator.hardy_multiquadric --param method=global " + kGrid + " -o '" +
                            out.string() + "'");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("from 120 points") && Catch::Contains("11 x 11 x 11"));
  const adit::Grid3D grid = adit::core::read_vti(out.string());
  REQUIRE(grid.dims == std::array<int, 3>{11, 11, 11});
  CHECK(grid.origin.x == 100.0);
  CHECK(grid.spacing.z == 2.0);
  const adit::Field* field = grid.fields.find("velocity");
  REQUIRE(field);
  for (const Sample& s : samples) CHECK(field->values[grid.index(s.i, s.j, s.k)] == Approx(s.value).margin(1e-8));
}

TEST_CASE("adit interpolate with Delaunay-linear fills the hull with a linear field") {
  std::vector<Sample> samples = node_samples(linear);
  for (int c = 0; c < 8; ++c)  // the box's corners, so the hull is the grid's box
    samples.push_back({10 * (c & 1), 10 * ((c >> 1) & 1), 10 * (c >> 2),
                       linear(100 + 20.0 * (c & 1), 200 + 20.0 * ((c >> 1) & 1), -50 + 20.0 * (c >> 2))});
  std::set<int> seen;
  std::vector<Sample> unique;
  for (const Sample& s : samples)
    if (seen.insert(s.i + 11 * s.j + 121 * s.k).second) unique.push_back(s);
  const fs::path csv = write_csv("adit-interpolate-linear.csv", unique);
  const fs::path out = fs::temp_directory_path() / "adit-interpolate-linear.vti";
  const auto run = run_adit("interpolate '" + csv.string() + "' --field velocity --plugin adit.interpolator.delaunay_linear " +
                            kGrid + " -o '" + out.string() + "'");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const adit::Grid3D grid = adit::core::read_vti(out.string());
  const adit::Field* field = grid.fields.find("velocity");
  REQUIRE(field);
  double worst = 0;
  for (int k = 0; k < 11; ++k)
    for (int j = 0; j < 11; ++j)
      for (int i = 0; i < 11; ++i) {
        const adit::Vec3 p = grid.point(i, j, k);
        worst = std::max(worst, std::abs(field->values[grid.index(i, j, k)] - linear(p.x, p.y, p.z)));
      }
  CHECK(worst < 1e-9);
}

TEST_CASE("adit interpolate refuses a malformed row naming its line and column") {
  const fs::path csv = fs::temp_directory_path() / "adit-interpolate-bad.csv";
  std::ofstream(csv) << "x,y,z,velocity\n0,0,0,1\n1,0,0,2\n\n1,1,abc,3\n";
  const auto run = run_adit("interpolate '" + csv.string() + "' --field velocity " + kGrid + " -o /tmp/never.vti");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("adit-interpolate-bad.csv:5: column 'z': 'abc' is not a number"));
  std::ofstream(csv) << "x,y,z,velocity\n0,0,0,1\n1,0\n";
  const auto short_row = run_adit("interpolate '" + csv.string() + "' --field velocity " + kGrid + " -o /tmp/never.vti");
  CHECK_THAT(short_row.err, Catch::Contains("adit-interpolate-bad.csv:3: 2 columns, the header has 4"));
}

TEST_CASE("adit interpolate names a missing field column, a header-only file and a bad grid") {
  const fs::path csv = fs::temp_directory_path() / "adit-interpolate-columns.csv";
  std::ofstream(csv) << "x,y,z,vp\n";
  const auto missing = run_adit("interpolate '" + csv.string() + "' --field velocity " + kGrid + " -o /tmp/never.vti");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("no column 'velocity'") && Catch::Contains("columns: x, y, z, vp"));
  const auto empty = run_adit("interpolate '" + csv.string() + "' --field vp " + kGrid + " -o /tmp/never.vti");
  CHECK_THAT(empty.err, Catch::Contains("no data rows"));
  const auto grid = run_adit("interpolate '" + csv.string() + "' --field vp --grid 0,0,0,1,1 -o /tmp/never.vti");
  CHECK(grid.exit_code == 2);
  CHECK_THAT(grid.err, Catch::Contains("9 numbers"));
}

TEST_CASE("adit interpolate refuses an id that is no interpolator and a parameter it does not take") {
  const fs::path csv = write_csv("adit-interpolate-ids.csv", node_samples(wavy));
  const auto wrong = run_adit("interpolate '" + csv.string() + "' --field velocity --plugin adit.interpolator.none " +
                              kGrid + " -o /tmp/never.vti");
  CHECK(wrong.exit_code != 0);
  CHECK_THAT(wrong.err, Catch::Contains("adit.interpolator.none"));
  const auto param = run_adit("interpolate '" + csv.string() + "' --field velocity --param nonsense=1 " + kGrid +
                              " -o /tmp/never.vti");
  CHECK(param.exit_code != 0);
  CHECK_THAT(param.err, Catch::Contains("nonsense"));
}
