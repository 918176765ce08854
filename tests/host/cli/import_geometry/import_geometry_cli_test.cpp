// `adit import` with the geometry (--json, --summary) and the polylines as a
// model fragment (--polylines-to): the ramp example's polylines drawn into a
// DXF here, imported back into polyline_sets, mesh to the very mesh of the
// example itself.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

const std::string kAdit = std::string(ADIT_BINARY_DIR) + "/bin/adit";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& command, const fs::path& out) {
  const int status = std::system((command + " > '" + out.string() + "' 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_folder(const std::string& leaf) {
  const fs::path dir = fs::path(ADIT_BINARY_DIR) / "tests" / ("import_geometry_" + leaf);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Each polyline of each set as a 3D POLYLINE on a layer named after its set.
std::string dxf_of_sets(const json& sets) {
  std::ostringstream d;
  d.precision(17);
  d << "0\nSECTION\n2\nENTITIES\n";
  for (const json& set : sets)
    for (const json& line : set["polylines"]) {
      const std::string layer = set["name"];
      d << "0\nPOLYLINE\n8\n"
        << layer << "\n66\n1\n70\n"
        << (8 | (line.value("closed", false) ? 1 : 0)) << "\n";
      for (const json& p : line["points"])
        d << "0\nVERTEX\n8\n"
          << layer << "\n10\n"
          << p[0].get<double>() << "\n20\n"
          << p[1].get<double>() << "\n30\n"
          << p[2].get<double>() << "\n70\n32\n";
      d << "0\nSEQEND\n8\n" << layer << "\n";
    }
  d << "0\nENDSEC\n0\nEOF\n";
  return d.str();
}

TEST_CASE("adit import --json holds the geometry, --summary only the counts") {
  const fs::path dir = fresh_folder("json");
  std::ofstream(dir / "plan.dxf")
      << "0\nSECTION\n2\nENTITIES\n"
         "0\nLWPOLYLINE\n8\nstope\n90\n3\n70\n1\n10\n0.5\n20\n1.25\n10\n4\n20\n1.25\n10\n4\n20\n7\n"
         "0\nLINE\n8\nroad\n10\n-1\n20\n-2\n30\n-3\n11\n5\n21\n6\n31\n7\n"
         "0\nENDSEC\n0\nEOF\n";
  REQUIRE(run(kAdit + " import '" + (dir / "plan.dxf").string() + "' --json", dir / "full.json") ==
          0);
  const json full = json::parse(slurp(dir / "full.json"));
  REQUIRE(full["geometry"]["polylines"].size() == 2);
  json stope, road;
  for (const json& p : full["geometry"]["polylines"]) (p["layer"] == "stope" ? stope : road) = p;
  CHECK(stope["closed"] == true);
  CHECK(stope["points"] == json::parse("[[0.5, 1.25, 0], [4, 1.25, 0], [4, 7, 0]]"));
  CHECK(road["points"] == json::parse("[[-1, -2, -3], [5, 6, 7]]"));
  CHECK(full["totals"]["polyline_vertices"] == 5);

  REQUIRE(run(kAdit + " import '" + (dir / "plan.dxf").string() + "' --json --summary",
              dir / "summary.json") == 0);
  const json summary = json::parse(slurp(dir / "summary.json"));
  CHECK_FALSE(summary.contains("geometry"));
  CHECK(summary["totals"] == full["totals"]);
  fs::remove_all(dir);
}

TEST_CASE(
    "adit import --polylines-to writes polyline_sets by layer that a model meshes as the "
    "original") {
  const fs::path dir = fresh_folder("fragment");
  const fs::path example = fs::path(ADIT_SOURCE_DIR) / "assets/examples/tunnel_ramp.adit";
  json model = json::parse(slurp(example));
  std::ofstream(dir / "ramp.dxf") << dxf_of_sets(model["polyline_sets"]);

  REQUIRE(run(kAdit + " import '" + (dir / "ramp.dxf").string() + "' --polylines-to '" +
                  (dir / "fragment.json").string() + "'",
              dir / "import.txt") == 0);
  const json fragment = json::parse(slurp(dir / "fragment.json"));
  REQUIRE(fragment.size() == 1);
  const json& sets = fragment["polyline_sets"];
  REQUIRE(sets.size() == model["polyline_sets"].size());
  for (const json& set : model["polyline_sets"]) {
    bool found = false;
    for (const json& got : sets)
      if (got["name"] == set["name"]) {
        found = true;
        REQUIRE(got["polylines"].size() == set["polylines"].size());
        CHECK(got["polylines"][0]["points"] == set["polylines"][0]["points"]);
        CHECK(got["polylines"][0].value("closed", false) ==
              set["polylines"][0].value("closed", false));
      }
    CHECK(found);
  }

  // The example with its polylines replaced by the fragment's.
  model["polyline_sets"] = sets;
  std::ofstream(dir / "from_dxf.adit") << model.dump(1);
  REQUIRE(
      run(kAdit + " mesh '" + example.string() + "' -o '" + (dir / "original.obj").string() + "'",
          dir / "mesh1.txt") == 0);
  REQUIRE(run(kAdit + " mesh '" + (dir / "from_dxf.adit").string() + "' -o '" +
                  (dir / "from_dxf.obj").string() + "'",
              dir / "mesh2.txt") == 0);
  const std::string original = slurp(dir / "original.obj");
  CHECK(original.size() > 1000);
  CHECK(slurp(dir / "from_dxf.obj") == original);
  fs::remove_all(dir);
}

}  // namespace
