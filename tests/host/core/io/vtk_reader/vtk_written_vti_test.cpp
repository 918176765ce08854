// Image data written by VTK itself (vtkXMLImageDataWriter from
// python3-vtk9, binary + zlib with UInt64 headers as Adit writes them and
// with VTK's default UInt32 headers, compressed or not, and ASCII;
// write_vtk_image.py) read by Adit's .vti reader: dimensions, origin and
// spacing at mine coordinates, and the velocity and confidence at known
// nodes.
#include "core/io/vtk_reader.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

using namespace adit;

namespace {

std::string vtk_file(const std::string& mode) {
  const std::filesystem::path folder =
      std::filesystem::path(ADIT_BINARY_DIR) / "tests" / ("vtk_written_vti_" + mode);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string file = (folder / "tomography.vti").string();
  const std::string command = "/usr/bin/python3 '" ADIT_SOURCE_DIR
                              "/tests/host/core/io/vtk_reader/write_vtk_image.py' '" +
                              file + "' " + mode;
  REQUIRE(std::system(command.c_str()) == 0);
  return file;
}

Grid3D written_by_vtk(const std::string& mode) {
  return core::read_vti(vtk_file(mode));
}

}  // namespace

TEST_CASE("a .vti written by VTK's own writer reads back node by node, binary (either header type) and ASCII") {
  for (const std::string mode : {"binary", "binary-uint32", "raw-uint32", "ascii"}) {
    INFO(mode);
    const Grid3D grid = written_by_vtk(mode);
    CHECK(grid.name == "tomography");
    CHECK(grid.dims == std::array<int, 3>{4, 3, 2});
    CHECK(grid.origin.x == 500000.0);
    CHECK(grid.origin.y == 6000000.0);
    CHECK(grid.origin.z == -800.0);
    CHECK(grid.spacing.x == 10.0);
    CHECK(grid.spacing.y == 20.0);
    CHECK(grid.spacing.z == 5.0);
    const Field* velocity = grid.fields.find("velocity");
    const Field* confidence = grid.fields.find("confidence");
    REQUIRE(velocity);
    REQUIRE(confidence);
    REQUIRE(velocity->values.size() == 24);
    REQUIRE(confidence->values.size() == 24);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          const std::size_t n = grid.index(i, j, k);
          CHECK(velocity->values[n] ==
                5000.125 + 10 * i + 100 * j + 1000 * k);  // exact in binary and ASCII
          CHECK(confidence->values[n] == Approx((i + j + k) / 6.0).epsilon(1e-12));
        }
    // Node (3, 2, 1), the far corner, at its place in model coordinates.
    const Vec3 far = grid.point(3, 2, 1);
    CHECK(far.x == 500030.0);
    CHECK(far.y == 6000040.0);
    CHECK(far.z == -795.0);
  }
}
