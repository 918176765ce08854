// Image data written by VTK itself (vtkXMLImageDataWriter from
// python3-vtk9, write_vtk_image.py) in every data mode VTK has: ASCII,
// inline binary (base64), appended raw and appended base64 (VTK's
// default), zlib-compressed or not, UInt32 or UInt64 headers; read by
// Adit's .vti reader and through the document's dataset import: dimensions,
// origin and spacing at mine coordinates, and the velocity and confidence
// at every node. Damaged base64 is an error naming the file.
#include "core/io/vtk_reader.h"
#include "core/plugins/plugin_registry.h"
#include "render/dataset_import.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace adit;

namespace {

// Every file write_vtk_image.py writes in one size folder.
std::vector<std::string> file_names() {
  std::vector<std::string> names{"default.vti", "ascii.vti"};
  for (const char* layout : {"appended-raw", "appended-base64", "inline-base64"})
    for (const char* compressor : {"zlib", "none"})
      for (const char* header : {"UInt32", "UInt64"})
        names.push_back(std::string(layout) + "-" + compressor + "-" + header + ".vti");
  return names;
}

// Runs write_vtk_image.py into a folder of the test's own; returns it.
std::filesystem::path written_by_vtk(const std::string& test) {
  const std::filesystem::path folder =
      std::filesystem::path(ADIT_BINARY_DIR) / "tests" / ("vtk_written_vti_" + test);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string command = "/usr/bin/python3 '" ADIT_SOURCE_DIR
                              "/tests/host/core/io/vtk_reader/write_vtk_image.py' '" +
                              folder.string() + "'";
  REQUIRE(std::system(command.c_str()) == 0);
  return folder;
}

// The image write_vtk_image.py writes, node by node.
void check_image(const Grid3D& grid, const std::array<int, 3>& dims) {
  CHECK(grid.dims == dims);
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
  const std::size_t nodes = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  REQUIRE(velocity->values.size() == nodes);
  REQUIRE(confidence->values.size() == nodes);
  std::size_t wrong = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const std::size_t n = grid.index(i, j, k);
        // Exact in binary and ASCII (VTK prints doubles to round trip).
        if (velocity->values[n] != 5000.125 + 10 * i + 100 * j + 1000 * k) ++wrong;
        if (std::abs(confidence->values[n] - (i + j + k) / 6.0) > 1e-12) ++wrong;
      }
  CHECK(wrong == 0);
  // The far corner at its place in model coordinates.
  const Vec3 far = grid.point(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  CHECK(far.x == 500000.0 + 10.0 * (dims[0] - 1));
  CHECK(far.y == 6000000.0 + 20.0 * (dims[1] - 1));
  CHECK(far.z == -800.0 + 5.0 * (dims[2] - 1));
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("a .vti written by VTK's own writer in every data mode reads back node by node") {
  const std::filesystem::path folder = written_by_vtk("every_mode");
  for (const std::string& name : file_names()) {
    INFO(name);
    const Grid3D small = core::read_vti((folder / "small" / name).string());
    CHECK(small.name == std::filesystem::path(name).stem().string());
    check_image(small, {4, 3, 2});
    // Arrays of several compression blocks, the last one partial.
    check_image(core::read_vti((folder / "large" / name).string()), {41, 30, 20});
  }
}

TEST_CASE("a .vti in VTK's default and inline base64 modes opens through the dataset import") {
  const std::filesystem::path folder = written_by_vtk("import");
  const core::PluginRegistry no_plugins;
  for (const char* name :
       {"default.vti", "inline-base64-zlib-UInt64.vti", "inline-base64-none-UInt32.vti"}) {
    INFO(name);
    SilentProgress progress;
    std::vector<std::string> warnings;
    const core::DatasetData data = render::import_dataset(
        no_plugins, (folder / "large" / name).string(), "", progress, nullptr, warnings);
    REQUIRE(data.grids.size() == 1);
    check_image(data.grids[0], {41, 30, 20});
    CHECK(warnings.empty());
  }
}

TEST_CASE("damaged base64 in a .vti written by VTK is an error naming the file, line and array") {
  const std::filesystem::path folder = written_by_vtk("damaged");
  // Replaces the `nth` character of the base64 text that follows `marker`.
  auto damaged = [&](const std::string& name, const std::string& marker, std::size_t nth,
                     const std::string& with) {
    std::string text = read_text(folder / "small" / name);
    const std::size_t at = text.find(marker);
    REQUIRE(at != std::string::npos);
    const std::size_t data = text.find_first_not_of(" \n", at + marker.size());
    text.replace(data + nth, 1, with);
    const std::filesystem::path out = folder / ("damaged-" + name);
    write_text(out, text);
    return out.string();
  };
  const std::string appended = "<AppendedData encoding=\"base64\">\n   _";
  // The velocity array's data, inline: the text after its start tag.
  const std::string inline_velocity =
      "format=\"binary\" RangeMin=\"5000.125\" RangeMax=\"6230.125\">";

  const std::string bad_appended = damaged("default.vti", appended, 40, "*");
  CHECK_THROWS_WITH(core::read_vti(bad_appended),
                    Catch::Contains("damaged-default.vti:") &&
                        Catch::Contains("DataArray 'velocity'") &&
                        Catch::Contains("'*' at character 40 is not a base64 character"));
  const std::string bad_inline = damaged("inline-base64-none-UInt64.vti", inline_velocity, 9, "#");
  CHECK_THROWS_WITH(core::read_vti(bad_inline),
                    Catch::Contains("damaged-inline-base64-none-UInt64.vti:7:") &&
                        Catch::Contains("DataArray 'velocity'") &&
                        Catch::Contains("'#' at character"));
  const std::string early_pad = damaged("inline-base64-zlib-UInt32.vti", inline_velocity, 1, "=");
  CHECK_THROWS_WITH(
      core::read_vti(early_pad),
      Catch::Contains("damaged-inline-base64-zlib-UInt32.vti") && Catch::Contains("padding"));
  // The inline data cut short: the closing tag follows a few characters of it.
  std::string text = read_text(folder / "small" / "inline-base64-zlib-UInt64.vti");
  const std::size_t start = text.find(inline_velocity) + inline_velocity.size();
  const std::size_t end = text.find("</DataArray>", start);
  text.erase(start + 30, end - (start + 30));
  write_text(folder / "cut.vti", text);
  CHECK_THROWS_WITH(core::read_vti((folder / "cut.vti").string()),
                    Catch::Contains("cut.vti:7:") && Catch::Contains("DataArray 'velocity'") &&
                        (Catch::Contains("ends") || Catch::Contains("past the end")));
}
