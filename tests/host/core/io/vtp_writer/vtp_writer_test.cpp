#include "core/io/vtp_writer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

using namespace adit;

namespace {

// The whitespace-separated tokens of the DataArray named `name`.
std::vector<double> array_values(const std::string& text, const std::string& name) {
  const std::string open = "Name=\"" + name + "\"";
  const std::size_t at = text.find(open);
  REQUIRE(at != std::string::npos);
  const std::size_t begin = text.find('>', at) + 1;
  const std::size_t end = text.find("</DataArray>", begin);
  std::istringstream in(text.substr(begin, end - begin));
  std::vector<double> values;
  double v;
  while (in >> v) values.push_back(v);
  return values;
}

// The connectivity or offsets of the <Lines> or <Polys> block.
std::vector<double> cell_array(const std::string& text, const std::string& block, const std::string& name) {
  const std::size_t at = text.find("<" + block + ">");
  REQUIRE(at != std::string::npos);
  return array_values(text.substr(at), name);
}

long attribute(const std::string& text, const std::string& name) {
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(name + "=\"([0-9]+)\"")));
  return std::stol(m[1]);
}

RenderGeometry sample_geometry() {
  RenderGeometry g;
  g.scalar_name = "sigma1";
  g.scalar_min = 1;
  g.scalar_max = 9;
  RenderMesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.scalars = {1, 2, 3, 4};
  square.indices = {0, 1, 2, 0, 2, 3};  // no normals: computed
  g.triangle_meshes.push_back(square);
  RenderMesh line;
  line.positions = {{5.1e5, 7.2e6, -1000.125}, {5.1e5 + 1, 7.2e6, -1000.125}};
  line.scalars = {7, 8};
  line.indices = {0, 1};
  g.line_sets.push_back(line);
  GlyphSet glyphs;
  glyphs.shape.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  glyphs.shape.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  glyphs.shape.indices = {0, 1, 2};
  glyphs.instances.push_back({{10, 0, 0}, {Vec3{2, 0, 0}, Vec3{0, 3, 0}, Vec3{0, 0, 4}}, 9.0f});
  glyphs.instances.push_back({{20, 0, 0}, {Vec3{0, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1}}, 5.0f});
  g.glyph_sets.push_back(glyphs);
  return g;
}

}  // namespace

TEST_CASE("glyph instances expand through their frames", "[vtp_writer]") {
  GlyphSet set;
  set.shape.positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // The plane x + y + z = 1, facing (1, 1, 1).
  const double r = 1 / std::sqrt(3.0);
  set.shape.normals.assign(3, Vec3{r, r, r});
  set.shape.indices = {0, 1, 2};
  set.instances.push_back({{1, 2, 3}, {Vec3{2, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 0.5}}, 4.0f});
  const RenderMesh m = core::expand_glyphs(set);
  REQUIRE(m.positions.size() == 3);
  CHECK(m.positions[0] == Vec3{3, 2, 3});
  CHECK(m.positions[2] == Vec3{1, 2, 3.5});
  // Normals stay perpendicular to the stretched face (inverse transpose).
  for (const Vec3& n : m.normals) {
    CHECK(dot(n, m.positions[1] - m.positions[0]) == Approx(0).margin(1e-12));
    CHECK(dot(n, m.positions[2] - m.positions[0]) == Approx(0).margin(1e-12));
    CHECK(dot(n, n) == Approx(1));
    CHECK(dot(n, cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0])) > 0);
  }
  CHECK(m.scalars == std::vector<float>{4, 4, 4});
  // A mirroring frame flips the winding so the face still faces its normal.
  set.instances[0].axes[2] = Vec3{0, 0, -0.5};
  const RenderMesh mirrored = core::expand_glyphs(set);
  const Vec3 face = cross(mirrored.positions[mirrored.indices[1]] - mirrored.positions[mirrored.indices[0]],
                          mirrored.positions[mirrored.indices[2]] - mirrored.positions[mirrored.indices[0]]);
  CHECK(dot(face, mirrored.normals[0]) > 0);
}

TEST_CASE("vtp holds every part with consistent counts, indices and data", "[vtp_writer]") {
  std::ostringstream out;
  core::write_vtp(sample_geometry(), out, {}, core::VtkEncoding::Ascii);
  const std::string text = out.str();
  // Points: square 4 + glyphs 2 x 3 + line 2.
  CHECK(attribute(text, "NumberOfPoints") == 12);
  CHECK(attribute(text, "NumberOfPolys") == 4);
  CHECK(attribute(text, "NumberOfLines") == 1);
  const std::size_t points_at = text.find("<Points>");
  REQUIRE(points_at != std::string::npos);
  std::istringstream point_text(text.substr(text.find('>', text.find("<DataArray", points_at)) + 1));
  std::vector<double> xyz(36);
  for (double& v : xyz) point_text >> v;
  CHECK(xyz[3 * 5] == 12.0);   // second glyph vertex of instance 1: origin 10 + 2 * x
  CHECK(xyz[3 * 8 + 1] == 1);  // instance 2 maps x to +y
  CHECK(xyz[3 * 10 + 2] == -1000.125);
  const auto scalars = array_values(text, "sigma1");
  CHECK(scalars == std::vector<double>{1, 2, 3, 4, 9, 9, 9, 5, 5, 5, 7, 8});
  const auto normals = array_values(text, "Normals");
  REQUIRE(normals.size() == 36);
  CHECK(normals[2] == Approx(1.0));  // the square faces +z (computed)
  const auto parts = array_values(text, "part");
  CHECK(parts == std::vector<double>{2, 0, 0, 1, 1});  // lines first, then polys
  CHECK(cell_array(text, "Polys", "connectivity") == std::vector<double>{0, 1, 2, 0, 2, 3, 4, 5, 6, 7, 8, 9});
  CHECK(cell_array(text, "Polys", "offsets") == std::vector<double>{3, 6, 9, 12});
  CHECK(cell_array(text, "Lines", "connectivity") == std::vector<double>{10, 11});
  CHECK(cell_array(text, "Lines", "offsets") == std::vector<double>{2});
  // Mine coordinates survive to the millimetre.
  CHECK(text.find("-1000.125") != std::string::npos);
  CHECK(text.find("7200000") != std::string::npos);
}

TEST_CASE("vtp writer rejects bad indices and unwritable paths", "[vtp_writer]") {
  RenderGeometry g = sample_geometry();
  g.triangle_meshes[0].indices.push_back(17);
  std::ostringstream out;
  CHECK_THROWS_WITH(core::write_vtp(g, out), Catch::Contains("17"));
  CHECK_THROWS_WITH(core::write_vtp_file(sample_geometry(), "/nonexistent/dir/x.vtp"), Catch::Contains("/nonexistent/dir/x.vtp"));
  std::ostringstream empty;
  CHECK_NOTHROW(core::write_vtp(RenderGeometry{}, empty));
  CHECK(empty.str().find("NumberOfPoints=\"0\"") != std::string::npos);
}

TEST_CASE("vtp refuses NaN and inf values, naming the point, and keeps the old file", "[vtp_writer]") {
  const std::string path = (std::filesystem::temp_directory_path() / "adit_vtp_writer_refused.vtp").string();
  core::write_vtp_file(sample_geometry(), path);
  std::ifstream first(path, std::ios::binary);
  const std::string before((std::istreambuf_iterator<char>(first)), std::istreambuf_iterator<char>());
  RenderGeometry g = sample_geometry();
  g.triangle_meshes[0].scalars[2] = std::nanf("");
  CHECK_THROWS_WITH(core::write_vtp_file(g, path),
                    Catch::Contains(path) && Catch::Contains("'sigma1'") && Catch::Contains("NaN") && Catch::Contains("point 2"));
  g = sample_geometry();
  g.line_sets[0].positions[1].y = INFINITY;
  CHECK_THROWS_WITH(core::write_vtp_file(g, path), Catch::Contains("coordinate") && Catch::Contains("point 11"));
  std::ifstream after(path, std::ios::binary);
  CHECK(std::string((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>()) == before);
  std::filesystem::remove(path);
}

TEST_CASE("vtp carries units, part names and metadata as field data, binary by default", "[vtp_writer]") {
  RenderGeometry g = sample_geometry();
  g.scalar_unit = "MPa";
  core::ResultMetadata m;
  m.model_name = "sphere.adit";
  std::ostringstream ascii, binary;
  core::write_vtp(g, ascii, m, core::VtkEncoding::Ascii);
  core::write_vtp(g, binary, m);
  for (const std::string& text : {ascii.str(), binary.str()}) {
    const std::size_t field_data = text.find("<FieldData>");
    REQUIRE(field_data < text.find("<Piece"));
    for (const char* name : {"stress_unit", "sign_convention", "model_name", "part_names", "scalar_unit", "scalar_range"})
      CHECK(text.find("Name=\"" + std::string(name) + "\"", field_data) < text.find("</FieldData>"));
  }
  CHECK(binary.str().find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(binary.str().find("<AppendedData encoding=\"raw\">") != std::string::npos);
  CHECK(ascii.str().find("AppendedData") == std::string::npos);
}

TEST_CASE("banded contours keep the true values, the band goes in its own cell array", "[vtp_writer]") {
  // sample_geometry's square: sigma1 1, 2, 3, 4 at its corners over the range
  // [1, 9] in 4 bands of 2: triangle (1, 2, 3) has mean 2 (band 0), triangle
  // (1, 3, 4) mean 2.67 (band 0 too); scaled so the second reaches band 1.
  RenderGeometry g = sample_geometry();
  g.triangle_meshes[0].scalars = {1, 2, 3, 6};
  std::ostringstream out;
  core::write_vtp(g, out, {}, core::VtkEncoding::Ascii, 4);
  const std::string text = out.str();
  CHECK(array_values(text, "sigma1") == std::vector<double>{1, 2, 3, 6, 9, 9, 9, 5, 5, 5, 7, 8});
  // Cells: the line (no band), the two triangles, the two glyph triangles.
  CHECK(array_values(text, "sigma1_band") == std::vector<double>{-1, 0, 1, -1, -1});
  CHECK(array_values(text, "sigma1_band_levels") == std::vector<double>{1, 3, 5, 7, 9});
  // Smooth (no bands): no band array.
  std::ostringstream smooth;
  core::write_vtp(g, smooth, {}, core::VtkEncoding::Ascii);
  CHECK(smooth.str().find("sigma1_band") == std::string::npos);
}
