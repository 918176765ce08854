// The VTK writers' output read back with a small XML reader: well-formed
// (every element closed in order), the counts in the headers match the data,
// and the values survive the round trip.
#include "core/io/vtk_writer.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cstdio>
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

std::vector<double> numbers(const XmlElement& e) {
  std::istringstream in(e.text);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

const XmlElement* array_named(const XmlElement& data, const std::string& name) {
  for (const XmlElement& c : data.children)
    if (c.name == "DataArray" && c.attributes.at("Name") == name) return &c;
  return nullptr;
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
  write_vtu(path, {a, b});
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
  CHECK(numbers(*array_named(*piece.child("CellData"), "surface")).back() == 1);
  std::remove(path.c_str());
}

TEST_CASE("grids are written as image data with their mask") {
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
  write_vti(path, g);
  const XmlElement root = read_back(path);
  const XmlElement& image = *root.child("ImageData");
  CHECK(image.attributes.at("WholeExtent") == "0 2 0 1 0 1");
  CHECK(image.attributes.at("Origin") == "10 20 -30");
  CHECK(image.attributes.at("Spacing") == "0.5 1 2");
  const XmlElement& data = *image.child("Piece")->child("PointData");
  CHECK(numbers(*array_named(data, "sigma1")) == s);
  const std::vector<double> mask = numbers(*array_named(data, "mask"));
  REQUIRE(mask.size() == 12);
  CHECK(mask[4] == 1);
  CHECK(mask[5] == 0);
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

}  // namespace
}  // namespace adit::core
