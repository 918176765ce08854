// `adit mesh MODEL -o OUT --file-axes AXES`: what is written in another axis
// convention reads back, with the same mapping, as the plain export.
#include "run_adit.h"

#include "signed_volume.h"
#include "surface_reader.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

using namespace adit;

namespace {

const std::string kModel = std::string(ADIT_SOURCE_DIR) + "/assets/examples/tunnel_ramp.adit";

std::string out_path(const std::string& name) { return std::string(ADIT_BINARY_DIR) + "/tests/mesh_cli_" + name; }

test::Run mesh(const std::string& out, const std::string& extra = "") {
  return test::run_adit("mesh '" + kModel + "' -o '" + out + "' " + extra, ADIT_BUILD_PLUGIN_DIR);
}

std::vector<TriangleSurface> read_back(const std::string& path, const std::string& axes) {
  SilentProgress progress;
  return surface_io::read_surface_file(path, viz::AxisMapping::parse(axes), progress).surfaces;
}

using test::signed_volume;

// Corner k of triangle t. The readers number nodes by first use, so meshes
// are compared by the positions of each triangle's corners, in order.
Vec3 corner(const TriangleSurface& s, std::size_t t, int k) { return s.vertices[s.triangles[t][k]]; }

// The same triangles with the same corners in the same order (so the same normals).
bool same_mesh(const TriangleSurface& a, const TriangleSurface& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles.size() != b.triangles.size()) return false;
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (!(corner(a, t, k) == corner(b, t, k))) return false;
  return true;
}

}  // namespace

TEST_CASE("adit mesh --file-axes writes a mesh that reads back with the same mapping") {
  const std::string plain = out_path("plain.obj");
  const test::Run base = mesh(plain);
  INFO(base.out << base.err);
  REQUIRE(base.exit_code == 0);
  const auto expected = read_back(plain, "x y z");
  REQUIRE(expected.size() == 1);
  const double volume = signed_volume(expected[0]);
  REQUIRE(volume != 0);

  struct Case {
    const char* file_axes;  // as given to adit mesh
    const char* printed;    // the importer text it prints
    bool mirrors;
  };
  for (const Case& c : {Case{"north,east,down", "y x -z", false}, Case{"y x -z", "y x -z", false},
                        Case{"east,north,down", "x y -z", true}, Case{"-x,z,y", "-x z y", false}, Case{"x,-y,z", "x -y z", true}}) {
    INFO(c.file_axes);
    const std::string out = out_path("mapped.obj");
    const test::Run run = mesh(out, std::string("--file-axes '") + c.file_axes + "'");
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(run.out.find(std::string("read it back with --param axes='") + c.printed + "'") != std::string::npos);
    // With the same mapping (either spelling): the model's coordinates and
    // windings exactly (OBJ keeps every digit, and the maps are signed
    // permutations, so nothing is rounded).
    for (const char* axes : {c.file_axes, c.printed}) {
      const auto back = read_back(out, axes);
      REQUIRE(back.size() == 1);
      CHECK(same_mesh(back[0], expected[0]));
    }
    // In the file's own frame the coordinates are permuted and signed, and
    // a mirroring map reversed each triangle, so the volume keeps its sign:
    // normals still point from the opening into the rock.
    const auto raw = read_back(out, "x y z");
    REQUIRE(raw.size() == 1);
    const auto mapping = viz::AxisMapping::parse(c.printed);
    CHECK(mapping.mirrors() == c.mirrors);
    CHECK(mapping.to_model(corner(raw[0], 0, 0)) == corner(expected[0], 0, 0));
    CHECK(mapping.to_model(corner(raw[0], 0, 1)) == corner(expected[0], 0, c.mirrors ? 2 : 1));
    CHECK(signed_volume(raw[0]) == Approx(volume).epsilon(1e-9));
    std::remove(out.c_str());
  }
  std::remove(plain.c_str());
}

TEST_CASE("adit mesh --file-axes refuses an unreadable mapping and documents the option") {
  const test::Run bad = mesh(out_path("bad.obj"), "--file-axes north,north,up");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--file-axes: axis mapping 'north,north,up'") != std::string::npos);
  const test::Run help = test::run_adit("mesh --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--file-axes AXES") != std::string::npos);
}
