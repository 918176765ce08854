// A criterion in which sigma2 matters, end to end: `adit probe` with the
// Drucker-Prager plugin ("middle" cone from c = 10 MPa, phi = 30 deg) around
// the 162-node sphere. Each probed point's strength factor must be the
// closed form of docs/strength-factor.md computed here from the s1, s2, s3
// the program wrote beside it: along the stress-ratio path from
// (s3, s3, s3) the cone's margin is linear, so
//   t = (3 alpha s3 + k) / (sqrt(J2(d)) - alpha I1(d)),  d = (s1 - s3, s2 - s3, 0),
//   SF = (s3 + t (s1 - s3)) / s1.
// With sigma2 dropped (s2 = s3) the value differs by percents: the check
// fails if any step of the pipeline loses sigma2.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// alpha and k of the cone through Mohr-Coulomb's tensile corners, by hand
// for sin(phi) = 1/2: alpha = 2 / (7 sqrt 3), k = 60 / 7 MPa.
const double kAlpha = 2.0 / (7.0 * std::sqrt(3.0));
constexpr double kK = 60.0 / 7.0;

double cone_stress_ratio(double s1, double s2, double s3) {
  const double d1 = s1 - s3, d2 = s2 - s3;
  const double root_j2 = std::sqrt((d1 - d2) * (d1 - d2) + d2 * d2 + d1 * d1) / std::sqrt(6.0);
  const double t = (3.0 * kAlpha * s3 + kK) / (root_j2 - kAlpha * (d1 + d2));
  return (s3 + t * d1) / s1;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace

TEST_CASE("adit probe's strength factor with Drucker-Prager uses sigma2, by the closed form") {
  const fs::path dir = fs::path(ADIT_BINARY_DIR) / "tests" / "strength_cli_polyaxial";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string sphere =
      std::string(ADIT_SOURCE_DIR) + "/assets/examples/surfaces/icosphere_2.obj";
  std::ofstream(dir / "model.adit") << R"({"format": "adit-model", "version": 1,
    "material": {"E": 50000.0, "nu": 0.25, "criterion": {"plugin": "adit.failure_criterion.drucker_prager",
      "parameters": {"cohesion": 10.0, "friction_angle": 30.0, "matching": "middle"}}},
    "field_stress": {"sxx": 30, "syy": 20, "szz": 15, "sxy": 0, "syz": 0, "szx": 0},
    "excavations": [{"name": "sphere", "surface": ")" +
                                           sphere + R"("}]})";
  std::ofstream(dir / "points.csv")
      << "x,y,z\n0,0,1.5\n2,0,0\n0,1.2,0.3\n-1.1,0.4,0.6\n0.7,-0.9,-0.8\n3,3,3\n";
  const std::string command = std::string(ADIT_BINARY_DIR) + "/bin/adit probe " +
                              (dir / "model.adit").string() + " --points " +
                              (dir / "points.csv").string() + " -o " + (dir / "out.csv").string() +
                              " --threads 2 > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);

  std::ifstream out(dir / "out.csv");
  std::string line;
  REQUIRE(std::getline(out, line));
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    FAIL("no column " << name << " in " << line);
    return std::size_t{0};
  };
  const std::size_t s1 = column("s1"), s2 = column("s2"), s3 = column("s3"),
                    sf = column("strength_factor");
  int rows = 0, sigma2_matters = 0;
  while (std::getline(out, line)) {
    const std::vector<std::string> cells = split(line);
    REQUIRE(cells.size() == header.size());
    const double a = std::stod(cells[s1]), b = std::stod(cells[s2]), c = std::stod(cells[s3]);
    const double factor = std::stod(cells[sf]);
    INFO("s1 " << a << ", s2 " << b << ", s3 " << c);
    REQUIRE(a > 0.0);  // the regular case: no tension fallback
    // Written with 17 digits; the root finder stops at ~1e-15: 1e-9 relative.
    CHECK(factor == Approx(cone_stress_ratio(a, b, c)).epsilon(1e-9));
    if (std::abs(cone_stress_ratio(a, c, c) - factor) > 0.01 * factor) ++sigma2_matters;
    ++rows;
  }
  CHECK(rows == 6);
  CHECK(sigma2_matters >= 3);
}
