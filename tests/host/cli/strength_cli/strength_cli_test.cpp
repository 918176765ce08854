// `adit solve` and `adit probe` with a failure criterion: a 162-node sphere
// (assets/examples/surfaces/icosphere_2.obj) in rock with a Mohr-Coulomb
// criterion, solved by the real executable and plugins. The strength factor
// the program writes is checked against the closed-form Mohr-Coulomb value
// computed here from the principal stresses the program wrote next to it.
#include "core/io/vtk_reader.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kAdit = std::string(ADIT_BINARY_DIR) + "/bin/adit";
constexpr double kPi = 3.14159265358979323846;

// The model's criterion: Mohr-Coulomb, c = 10 MPa, phi = 30 degrees.
constexpr double kCohesion = 10.0, kFriction = 30.0;

// Closed-form Mohr-Coulomb in principal stresses (compression positive),
// written with sin(phi) rather than the plugin's tan(45 + phi/2):
//   sigma1f = q + k sigma3, k = (1 + sin phi) / (1 - sin phi),
//   q = 2 c cos(phi) / (1 - sin phi);
// the failure circle at mean stress p has radius c cos(phi) + p sin(phi).
struct MohrCoulomb {
  double c, phi_deg;
  double sin_phi() const { return std::sin(phi_deg * kPi / 180.0); }
  double cos_phi() const { return std::cos(phi_deg * kPi / 180.0); }
  double k() const { return (1 + sin_phi()) / (1 - sin_phi()); }
  double q() const { return 2 * c * cos_phi() / (1 - sin_phi()); }
  double apex() const { return -c * cos_phi() / sin_phi(); }  // most tensile sigma3 on the envelope
  double stress_ratio(double s1, double s3) const { return (q() + k() * s3) / s1; }
  double shear_ratio(double s1, double s3) const {
    return (c * cos_phi() + 0.5 * (s1 + s3) * sin_phi()) / (0.5 * (s1 - s3));
  }
};

// Exit status of a shell command; its stderr goes to `err` when given.
int run(const std::string& command, const fs::path& err = "/dev/null") {
  const int status = std::system((command + " > /dev/null 2> " + err.string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path make_model_folder(const std::string& leaf) {
  const fs::path dir = fs::path(ADIT_BINARY_DIR) / "tests" / ("strength_cli_" + leaf);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string sphere = std::string(ADIT_SOURCE_DIR) + "/assets/examples/surfaces/icosphere_2.obj";
  // Unequal far-field stresses, so the strength factor varies over the wall.
  // The grid's points are 1.25 m apart: the centre is inside the unit
  // sphere, every other point at least 0.25 m outside it.
  std::ofstream(dir / "model.adit") << R"({
  "format": "adit-model", "version": 1,
  "material": {"E": 50000.0, "nu": 0.25,
    "criterion": {"plugin": "adit.mohr_coulomb",
                  "parameters": {"cohesion": 10.0, "friction_angle": 30.0}}},
  "field_stress": {"sxx": 30, "syy": 20, "szz": 15, "sxy": 0, "syz": 0, "szx": 0},
  "excavations": [{"name": "sphere", "surface": ")" + sphere + R"("}],
  "grids": [{"name": "box", "origin": [-2.5, -2.5, -2.5], "size": [5, 5, 5], "cells": [4, 4, 4]}],
  "analysis": {"strength_factor": "stress_ratio"}
})";
  return dir;
}

// The values of the DataArray `name` within <section>...</section> of a VTK
// XML file written in ASCII ("nan" reads as NaN).
// The values of one array as the file stores them (binary or ASCII).
std::vector<double> data_array(const std::string& xml, const std::string& section, const std::string& name) {
  const auto arrays = adit::core::parse_vtk_arrays(xml, "result file");
  const auto it = arrays.find(section + "/" + name);
  return it == arrays.end() ? std::vector<double>{} : it->second;
}

struct WallValues {
  std::vector<double> sigma1, sigma3, factor;
};

WallValues wall_values(const fs::path& out) {
  const std::string walls = slurp(out / "walls.vtu");
  WallValues v{data_array(walls, "PointData", "sigma1"), data_array(walls, "PointData", "sigma3"),
               data_array(walls, "PointData", "strength_factor")};
  REQUIRE(v.sigma1.size() == 162);
  REQUIRE(v.sigma3.size() == 162);
  REQUIRE(v.factor.size() == 162);
  return v;
}

// The program's factors come from the stress tensor, ours from sigma1 and
// sigma3 written with 17 significant digits; the two principal-value
// computations agree to ~1e-14 of the stress, so 1e-9 leaves a wide margin
// while any formula or method mix-up (differences of percent) fails.
constexpr double kRelative = 1e-9;

void check_stress_ratio(const WallValues& v, const MohrCoulomb& mc) {
  for (std::size_t i = 0; i < v.factor.size(); ++i) {
    INFO("wall node " << i << ": sigma1 " << v.sigma1[i] << ", sigma3 " << v.sigma3[i]);
    // The regular case of the formula: no tension fallback, inside the
    // envelope's tensile limit, below the stored ceiling of 1000.
    REQUIRE(v.sigma1[i] > 0);
    REQUIRE(v.sigma3[i] > mc.apex());
    CHECK(v.factor[i] == Approx(mc.stress_ratio(v.sigma1[i], v.sigma3[i])).epsilon(kRelative));
  }
}

std::string solve_command(const fs::path& dir, const std::string& out, const std::string& extra = "") {
  return kAdit + " solve " + (dir / "model.adit").string() + " --out " + (dir / out).string() + " --threads 2" +
         extra;
}

TEST_CASE("adit solve writes the Mohr-Coulomb strength factor on the walls, by the closed form") {
  const fs::path dir = make_model_folder("walls");
  REQUIRE(run(solve_command(dir, "out")) == 0);
  const MohrCoulomb mc{kCohesion, kFriction};
  const WallValues v = wall_values(dir / "out");
  check_stress_ratio(v, mc);
  // The far field makes the wall both overstressed and safe somewhere.
  const double lowest = *std::min_element(v.factor.begin(), v.factor.end());
  CHECK(lowest < 1.0);
  CHECK(*std::max_element(v.factor.begin(), v.factor.end()) > 1.0);

  // Cell data carries it too.
  const std::string walls = slurp(dir / "out" / "walls.vtu");
  CHECK(data_array(walls, "CellData", "strength_factor").size() == 320);

  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  const nlohmann::json& sf = summary.at("strength_factor");
  CHECK(sf.at("criterion") == "adit.failure_criterion.mohr_coulomb");  // named by its plugin id in the model
  CHECK(sf.at("plugin") == "adit.mohr_coulomb");
  CHECK(sf.at("method") == "stress_ratio");
  CHECK(sf.at("parameters").at("cohesion") == 10.0);
  CHECK(sf.at("lowest_on_walls").get<double>() == Approx(lowest).epsilon(1e-12));

  SECTION("and on every grid point outside the opening, NaN inside") {
    const std::string grid = slurp(dir / "out" / "box.vti");
    const std::vector<double> s1 = data_array(grid, "PointData", "sigma1"),
                              s3 = data_array(grid, "PointData", "sigma3"),
                              factor = data_array(grid, "PointData", "strength_factor"),
                              mask = data_array(grid, "PointData", "inside_opening");
    REQUIRE(factor.size() == 125);
    REQUIRE(mask.size() == 125);
    int inside = 0;
    for (std::size_t i = 0; i < factor.size(); ++i) {
      INFO("grid point " << i);
      if (mask[i] != 0) {
        ++inside;
        CHECK(std::isnan(factor[i]));
        continue;
      }
      REQUIRE(s1[i] > 0);
      REQUIRE(s3[i] > mc.apex());
      CHECK(factor[i] == Approx(mc.stress_ratio(s1[i], s3[i])).epsilon(kRelative));
    }
    CHECK(inside == 1);  // the centre
  }
}

TEST_CASE("adit solve --set changes the criterion's parameters and the method") {
  const fs::path dir = make_model_folder("set");
  REQUIRE(run(solve_command(dir, "base")) == 0);
  const WallValues base = wall_values(dir / "base");

  SECTION("cohesion: the stress ratio grows by 2 (c' - c) cos(phi) / ((1 - sin phi) sigma1)") {
    // 14 without a decimal point is an integer in the model file: a real
    // parameter takes it.
    REQUIRE(run(solve_command(dir, "c14", " --set material.criterion.parameters.cohesion=14")) == 0);
    const WallValues v = wall_values(dir / "c14");
    const MohrCoulomb mc{14.0, kFriction};
    check_stress_ratio(v, mc);
    for (std::size_t i = 0; i < v.factor.size(); ++i) {
      INFO("wall node " << i);
      CHECK(v.sigma1[i] == base.sigma1[i]);  // the criterion does not touch the stresses
      const double growth = 2 * (14.0 - kCohesion) * mc.cos_phi() / ((1 - mc.sin_phi()) * v.sigma1[i]);
      CHECK(v.factor[i] - base.factor[i] == Approx(growth).epsilon(1e-7));
    }
    const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "c14" / "summary.json"));
    CHECK(summary.at("strength_factor").at("parameters").at("cohesion") == 14);
  }

  SECTION("method: shear_ratio gives (c cos phi + p sin phi) / S") {
    REQUIRE(run(solve_command(dir, "shear", " --set analysis.strength_factor=shear_ratio")) == 0);
    const WallValues v = wall_values(dir / "shear");
    const MohrCoulomb mc{kCohesion, kFriction};
    for (std::size_t i = 0; i < v.factor.size(); ++i) {
      INFO("wall node " << i << ": sigma1 " << v.sigma1[i] << ", sigma3 " << v.sigma3[i]);
      REQUIRE(v.sigma1[i] - v.sigma3[i] > 1.0);  // well away from the no-shear case
      CHECK(v.factor[i] == Approx(mc.shear_ratio(v.sigma1[i], v.sigma3[i])).epsilon(kRelative));
      // Both methods agree on which side of the envelope a state lies.
      CHECK((v.factor[i] < 1.0) == (base.factor[i] < 1.0));
    }
    const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "shear" / "summary.json"));
    CHECK(summary.at("strength_factor").at("method") == "shear_ratio");
  }

  SECTION("the criterion may be named by its component id as well") {
    REQUIRE(run(solve_command(dir, "by_id", " --set material.criterion.plugin=adit.failure_criterion.mohr_coulomb")) == 0);
    const WallValues v = wall_values(dir / "by_id");
    CHECK(v.factor == base.factor);
  }
}

TEST_CASE("adit solve refuses a criterion parameter out of range, naming it, with exit code 1") {
  const fs::path dir = make_model_folder("refused");
  const fs::path err = dir / "stderr.txt";
  SECTION("negative cohesion") {
    CHECK(run(solve_command(dir, "out", " --set material.criterion.parameters.cohesion=-1"), err) == 1);
    const std::string message = slurp(err);
    CHECK(message.find("'cohesion'") != std::string::npos);
    CHECK(message.find("material.criterion") != std::string::npos);
  }
  SECTION("friction angle of 95 degrees") {
    CHECK(run(solve_command(dir, "out", " --set material.criterion.parameters.friction_angle=95"), err) == 1);
    CHECK(slurp(err).find("'friction_angle'") != std::string::npos);
  }
  SECTION("a parameter the criterion does not have") {
    CHECK(run(solve_command(dir, "out", " --set material.criterion.parameters.cohesoin=3"), err) == 1);
    CHECK(slurp(err).find("'cohesoin'") != std::string::npos);
  }
  SECTION("a criterion no plugin provides") {
    CHECK(run(solve_command(dir, "out", " --set material.criterion.plugin=no-such-criterion"), err) == 1);
    CHECK(slurp(err).find("no failure criterion 'no-such-criterion'") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("adit probe adds a strength_factor column when the material has a criterion") {
  const fs::path dir = make_model_folder("probe");
  std::ofstream(dir / "points.csv") << "x,y,z\n0,0,0\n1.5,0,0\n0,0,1.5\n";
  REQUIRE(run(kAdit + " probe " + (dir / "model.adit").string() + " --points " + (dir / "points.csv").string() +
              " -o " + (dir / "out.csv").string()) == 0);
  std::istringstream lines(slurp(dir / "out.csv"));
  std::string line;
  std::getline(lines, line);
  CHECK(line == "x,y,z,sxx,syy,szz,sxy,syz,szx,s1,s2,s3,ux,uy,uz,inside,strength_factor");
  std::getline(lines, line);
  CHECK(line == "0,0,0,,,,,,,,,,,,,1,");  // inside: no values
  const MohrCoulomb mc{kCohesion, kFriction};
  for (int row = 0; row < 2; ++row) {
    REQUIRE(std::getline(lines, line));
    INFO(line);
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    REQUIRE(v.size() == 17);
    CHECK(v[15] == 0);
    CHECK(v[16] == Approx(mc.stress_ratio(v[9], v[11])).epsilon(kRelative));
  }
}

}  // namespace
