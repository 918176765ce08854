// The VTK writers' ASCII output read back with a small XML reader: well-
// formed (every element closed in order), the counts in the headers match
// the data, and the values survive the round trip; openings are NaN and
// hidden, field data is there, bad values are refused and a refused write
// leaves the old file. (VTK's own reader checks the same files in
// vtk_python/.)
#include "core/io/vtk_writer.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace adit::core {
namespace {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlElement> children;
  const XmlElement* child(const std::string& n) const {
    for (const XmlElement& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

// Enough XML for what the writers produce: a declaration, elements with
// quoted attributes, text. Fails the test on anything malformed.
class XmlReader {
 public:
  explicit XmlReader(std::string s) : s_(std::move(s)) {}
  XmlElement parse() {
    skip_space();
    if (s_.compare(pos_, 5, "<?xml") == 0) pos_ = s_.find("?>", pos_) + 2;
    skip_space();
    XmlElement root = element();
    skip_space();
    REQUIRE(pos_ == s_.size());
    return root;
  }

 private:
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  std::string name() {
    const std::size_t b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    REQUIRE(pos_ > b);
    return s_.substr(b, pos_ - b);
  }
  XmlElement element() {
    REQUIRE(s_[pos_] == '<');
    ++pos_;
    XmlElement e;
    e.name = name();
    while (true) {
      skip_space();
      REQUIRE(pos_ < s_.size());
      if (s_[pos_] == '/') {
        REQUIRE(s_[pos_ + 1] == '>');
        pos_ += 2;
        return e;
      }
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      const std::string key = name();
      REQUIRE(s_[pos_] == '=');
      REQUIRE(s_[pos_ + 1] == '"');
      const std::size_t end = s_.find('"', pos_ + 2);
      REQUIRE(end != std::string::npos);
      e.attributes[key] = s_.substr(pos_ + 2, end - pos_ - 2);
      pos_ = end + 1;
    }
    while (true) {
      const std::size_t lt = s_.find('<', pos_);
      REQUIRE(lt != std::string::npos);
      e.text += s_.substr(pos_, lt - pos_);
      pos_ = lt;
      if (s_[pos_ + 1] == '/') {
        pos_ += 2;
        REQUIRE(name() == e.name);
        REQUIRE(s_[pos_] == '>');
        ++pos_;
        return e;
      }
      e.children.push_back(element());
    }
  }
  std::string s_;
  std::size_t pos_ = 0;
};

XmlElement read_back(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return XmlReader(ss.str()).parse();
}

// strtod, unlike operator>>, reads VTK's "NaN".
std::vector<double> numbers(const XmlElement& e) {
  std::vector<double> v;
  const char* p = e.text.c_str();
  while (true) {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p) break;
    v.push_back(x);
    p = end;
  }
  return v;
}

const XmlElement* array_named(const XmlElement& data, const std::string& name) {
  for (const XmlElement& c : data.children)
    if (c.name == "DataArray" && c.attributes.at("Name") == name) return &c;
  return nullptr;
}

// A field data string array: each string's bytes as numbers, ended by 0.
const XmlElement* string_array(const XmlElement& dataset, const std::string& name) {
  const XmlElement* data = dataset.child("FieldData");
  REQUIRE(data);
  for (const XmlElement& c : data->children)
    if (c.name == "Array" && c.attributes.at("Name") == name) return &c;
  return nullptr;
}

std::vector<std::string> strings(const XmlElement& e) {
  CHECK(e.attributes.at("type") == "String");
  std::vector<std::string> out(1);
  for (double code : numbers(e)) {
    if (code == 0) out.emplace_back();
    else out.back() += static_cast<char>(code);
  }
  out.pop_back();
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string temp_path(const std::string& leaf) { return std::string(ADIT_BINARY_DIR) + "/vtk_writer_test_" + leaf; }

TEST_CASE("surfaces are written as a well-formed unstructured grid") {
  TriangleSurface a;
  a.name = "a";
  a.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e6 + 0.125}};
  a.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  a.point_fields.set({"displacement", FieldKind::Vector, "m", {0.1, 0.2, 0.3, 1, 2, 3, 4, 5, 6, 7, 8, 9}});
  a.cell_fields.set({"stress", FieldKind::SymTensor, "MPa", std::vector<double>(24, 1.5)});
  TriangleSurface b = a;
  b.name = "b";
  const std::string path = temp_path("walls.vtu");
  write_vtu(path, {a, b}, {}, VtkEncoding::Ascii);
  const XmlElement root = read_back(path);
  CHECK(root.name == "VTKFile");
  CHECK(root.attributes.at("type") == "UnstructuredGrid");
  const XmlElement& piece = *root.child("UnstructuredGrid")->child("Piece");
  CHECK(piece.attributes.at("NumberOfPoints") == "8");
  CHECK(piece.attributes.at("NumberOfCells") == "8");
  const std::vector<double> points = numbers(*piece.child("Points")->child("DataArray"));
  REQUIRE(points.size() == 24);
  CHECK(points[11] == 1e6 + 0.125);  // full precision
  const XmlElement& cells = *piece.child("Cells");
  const std::vector<double> conn = numbers(*array_named(cells, "connectivity"));
  REQUIRE(conn.size() == 24);
  CHECK(conn[12] == 4);  // second surface's indices are shifted
  CHECK(numbers(*array_named(cells, "offsets")).back() == 24);
  CHECK(numbers(*array_named(cells, "types")) == std::vector<double>(8, 5));
  const XmlElement* disp = array_named(*piece.child("PointData"), "displacement");
  REQUIRE(disp);
  CHECK(disp->attributes.at("NumberOfComponents") == "3");
  CHECK(numbers(*disp).size() == 24);
  CHECK(numbers(*disp)[0] == 0.1);
  const XmlElement* stress = array_named(*piece.child("CellData"), "stress");
  REQUIRE(stress);
  CHECK(stress->attributes.at("NumberOfComponents") == "6");
  CHECK(numbers(*stress).size() == 48);
  CHECK(numbers(*array_named(*piece.child("CellData"), "surface_index")).back() == 1);
  CHECK(strings(*string_array(*root.child("UnstructuredGrid"), "surface_names")) == std::vector<std::string>{"a", "b"});
  std::remove(path.c_str());
}

TEST_CASE("grids are written as image data with their openings as hidden NaN points") {
  Grid3D g;
  g.name = "box";
  g.origin = {10, 20, -30};
  g.spacing = {0.5, 1, 2};
  g.dims = {3, 2, 2};
  std::vector<double> s(g.point_count());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.25 * i;
  g.fields.set({"sigma1", FieldKind::Scalar, "MPa", s});
  g.mask.assign(g.point_count(), 0);
  g.mask[4] = 1;
  const std::string path = temp_path("grid.vti");
  write_vti(path, g, {}, VtkEncoding::Ascii);
  const XmlElement root = read_back(path);
  const XmlElement& image = *root.child("ImageData");
  CHECK(image.attributes.at("WholeExtent") == "0 2 0 1 0 1");
  CHECK(image.attributes.at("Origin") == "10 20 -30");
  CHECK(image.attributes.at("Spacing") == "0.5 1 2");
  const XmlElement& data = *image.child("Piece")->child("PointData");
  const std::vector<double> sigma1 = numbers(*array_named(data, "sigma1"));
  REQUIRE(sigma1.size() == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    if (i == 4) CHECK(std::isnan(sigma1[i]));
    else CHECK(sigma1[i] == s[i]);
  }
  const std::vector<double> inside = numbers(*array_named(data, "inside_opening"));
  const std::vector<double> ghost = numbers(*array_named(data, "vtkGhostType"));
  REQUIRE(inside.size() == 12);
  REQUIRE(ghost.size() == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    CHECK(inside[i] == (i == 4 ? 1 : 0));
    CHECK(ghost[i] == (i == 4 ? 2 : 0));  // vtkDataSetAttributes::HIDDENPOINT
  }
  CHECK(array_named(data, "mask") == nullptr);
  std::remove(path.c_str());
}

TEST_CASE("unwritable paths and inconsistent data are reported") {
  Grid3D g;
  g.dims = {2, 2, 2};
  CHECK_THROWS_WITH(write_vti("/nonexistent-folder/x.vti", g), Catch::Contains("/nonexistent-folder/x.vti"));
  g.mask.assign(3, 0);
  CHECK_THROWS_AS(write_vti(temp_path("bad.vti"), g), Error);
  TriangleSurface s;
  s.vertices = {{0, 0, 0}};
  s.triangles = {{0, 1, 2}};
  CHECK_THROWS_AS(write_vtu(temp_path("bad.vtu"), {s}), Error);
}

Grid3D grid_with_opening() {
  Grid3D g;
  g.name = "box";
  g.dims = {4, 3, 2};
  std::vector<double> s(g.point_count()), t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = 1.0 + i;
    t.insert(t.end(), {1.0 * i, 2, 3, 4, 5, 6});
  }
  g.fields.set({"sigma1", FieldKind::Scalar, "MPa", s});
  g.fields.set({"stress", FieldKind::SymTensor, "MPa", t});
  g.mask.assign(g.point_count(), 0);
  g.mask[5] = g.mask[6] = 1;
  return g;
}

TEST_CASE("NaN is written only inside openings, and NaN or inf elsewhere is refused naming file, field and item") {
  Grid3D g = grid_with_opening();
  g.fields.find("sigma1")->values[6] = std::nan("");  // inside: allowed, written as NaN anyway
  g.fields.find("stress")->values[6 * 5 + 2] = INFINITY;
  CHECK_NOTHROW(write_vti(temp_path("holes.vti"), g, {}, VtkEncoding::Ascii));
  g.fields.find("sigma1")->values[7] = std::nan("");
  CHECK_THROWS_WITH(write_vti(temp_path("nan.vti"), g),
                    Catch::Contains("nan.vti") && Catch::Contains("'sigma1'") && Catch::Contains("NaN") &&
                        Catch::Contains("point 7"));
  g = grid_with_opening();
  g.fields.find("stress")->values[6 * 9 + 4] = -INFINITY;
  CHECK_THROWS_WITH(write_vti(temp_path("inf.vti"), g, {}, VtkEncoding::Ascii),
                    Catch::Contains("inf.vti") && Catch::Contains("'stress'") && Catch::Contains("infinite") &&
                        Catch::Contains("point 9"));

  TriangleSurface s;
  s.name = "drive";
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.cell_fields.set({"strength_factor", FieldKind::Scalar, "", {1.5, INFINITY}});
  CHECK_THROWS_WITH(write_vtu(temp_path("walls.vtu"), {s}),
                    Catch::Contains("walls.vtu") && Catch::Contains("'strength_factor'") && Catch::Contains("cell 1"));
  s.cell_fields.fields.clear();
  s.point_fields.set({"sigma1", FieldKind::Scalar, "MPa", {1, 2, std::nan(""), 4}});
  CHECK_THROWS_WITH(write_vtu(temp_path("walls.vtu"), {s}), Catch::Contains("'sigma1'") && Catch::Contains("point 2"));
  s.point_fields.fields.clear();
  s.vertices[3].z = INFINITY;
  CHECK_THROWS_WITH(write_vtu(temp_path("walls.vtu"), {s}), Catch::Contains("coordinate") && Catch::Contains("point 3"));
}

TEST_CASE("a refused write leaves the old file untouched and no temporary file behind") {
  const std::filesystem::path folder = temp_path("atomic");
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "grid.vti").string();
  Grid3D g = grid_with_opening();
  write_vti(path, g);
  const std::string before = read_text(path);
  REQUIRE(!before.empty());
  g.fields.find("sigma1")->values[0] = INFINITY;
  CHECK_THROWS_AS(write_vti(path, g), Error);
  CHECK(read_text(path) == before);
  CHECK(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()) == 1);
  std::filesystem::remove_all(folder);
}

TEST_CASE("every file carries units, sign convention and the metadata it is given") {
  ResultMetadata m;
  m.model_name = "powerhouse.adit";
  m.far_field = std::array<double, 6>{10, 20, 30, 1, 2, 3};
  m.solver_id = "adit.bem_solver";
  m.solver_settings = {{"tolerance", "1e-08"}, {"threads", "2"}};
  const std::string path = temp_path("meta.vti");
  write_vti(path, grid_with_opening(), m, VtkEncoding::Ascii);
  const XmlElement image = *read_back(path).child("ImageData");
  auto one = [&](const std::string& name) {
    const XmlElement* a = string_array(image, name);
    REQUIRE(a);
    return strings(*a);
  };
  CHECK(one("stress_unit") == std::vector<std::string>{"MPa"});
  CHECK(one("length_unit") == std::vector<std::string>{"m"});
  CHECK(one("sign_convention") == std::vector<std::string>{"compression positive"});
  CHECK(one("model_name") == std::vector<std::string>{"powerhouse.adit"});
  CHECK(one("solver") == std::vector<std::string>{"adit.bem_solver"});
  CHECK(one("solver_settings") == std::vector<std::string>{"tolerance = 1e-08", "threads = 2"});
  const XmlElement* far = array_named(*image.child("FieldData"), "far_field_stress");
  REQUIRE(far);
  CHECK(numbers(*far) == std::vector<double>{10, 20, 30, 1, 2, 3});
  // Without metadata: the units and convention only.
  write_vti(path, grid_with_opening(), {}, VtkEncoding::Ascii);
  const XmlElement bare = *read_back(path).child("ImageData");
  CHECK(string_array(bare, "stress_unit") != nullptr);
  CHECK(string_array(bare, "model_name") == nullptr);
  CHECK(array_named(*bare.child("FieldData"), "far_field_stress") == nullptr);
  std::remove(path.c_str());
}

TEST_CASE("binary files are appended zlib blocks in VTK's layout") {
  // 100,000 doubles: three full 32 KiB blocks and a partial one.
  std::vector<double> values(100000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::sin(0.001 * i);
  const std::string packed = zlib_blocks(values.data(), values.size() * sizeof(double));
  auto u64 = [&](std::size_t at) {
    std::uint64_t v;
    std::memcpy(&v, packed.data() + at, 8);
    return v;
  };
  const std::size_t bytes = values.size() * sizeof(double);
  CHECK(u64(0) == (bytes + kVtkBlockSize - 1) / kVtkBlockSize);
  CHECK(u64(8) == kVtkBlockSize);
  CHECK(u64(16) == bytes % kVtkBlockSize);
  std::uint64_t total = 24 + 8 * u64(0);
  for (std::uint64_t b = 0; b < u64(0); ++b) total += u64(24 + 8 * b);
  CHECK(total == packed.size());
  const std::string back = unzip_blocks(packed.data(), packed.size(), "test");
  REQUIRE(back.size() == bytes);
  CHECK(std::memcmp(back.data(), values.data(), bytes) == 0);
  CHECK_THROWS_WITH(unzip_blocks(packed.data(), packed.size() - 10, "cut"), Catch::Contains("cut"));

  const std::string path = temp_path("binary.vti");
  write_vti(path, grid_with_opening());
  const std::string text = read_text(path);
  CHECK(text.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(text.find("<AppendedData encoding=\"raw\">\n_") != std::string::npos);
  CHECK(text.find("format=\"ascii\"") < text.find("<Piece"));  // only the field data is text
  std::remove(path.c_str());
}

}  // namespace
}  // namespace adit::core
