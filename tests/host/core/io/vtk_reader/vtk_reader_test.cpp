#include "core/io/vtk_reader.h"
#include "core/io/vtk_writer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace adit;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("adit_vtk_reader_" + name)).string();
}

}  // namespace

TEST_CASE("a grid written by the solver's writer reads back identically, binary or ASCII", "[vtk_reader]") {
  Grid3D g;
  g.name = "whatever";
  g.dims = {3, 2, 4};
  g.origin = {4.5e5, 6.9e6, -1234.5};
  g.spacing = {2.5, 1.25, 3};
  Field s{"strength_factor", FieldKind::Scalar, "", {}};
  Field u{"displacement", FieldKind::Vector, "m", {}};
  Field t{"stress", FieldKind::SymTensor, "MPa", {}};
  g.mask.assign(g.point_count(), 0);
  g.mask[7] = g.mask[8] = 1;
  for (std::size_t n = 0; n < g.point_count(); ++n) {
    // Grids hold 0 inside openings; the file holds NaN there.
    const double k = g.mask[n] ? 0.0 : 1.0;
    s.values.push_back(k / (n + 3));
    u.values.insert(u.values.end(), {k * 1e-3 * n, k * -2e-3 * n, k * M_PI * n});
    t.values.insert(t.values.end(), {k * n, k * 2.0, k * 3.0, k * 0.1, k * 0.2, k * std::sqrt(2.0) * n});
  }
  g.fields.set(s);
  g.fields.set(u);
  g.fields.set(t);
  for (const core::VtkEncoding encoding : {core::VtkEncoding::Binary, core::VtkEncoding::Ascii}) {
    const std::string path = temp_path("grid.vti");
    core::write_vti(path, g, {}, encoding);
    const Grid3D r = core::read_vti(path);
    CHECK(r.name == "adit_vtk_reader_grid");
    CHECK(r.dims == g.dims);
    CHECK(r.origin == g.origin);
    CHECK(r.spacing == g.spacing);
    CHECK(r.mask == g.mask);
    REQUIRE(r.fields.fields.size() == 3);  // inside_opening and vtkGhostType are the mask
    for (const Field& f : g.fields.fields) {
      const Field* back = r.fields.find(f.name);
      REQUIRE(back);
      CHECK(back->kind == f.kind);
      REQUIRE(back->values == f.values);  // exact: raw doubles, or shortest round-trip text
    }
    std::filesystem::remove(path);
  }
}

TEST_CASE("a NaN point in a file without the mask arrays is read as inside an opening", "[vtk_reader]") {
  const std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 2 0 0 0 0\" "
      "Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 2 0 0 0 0\">\n<PointData>\n"
      "<DataArray type=\"Float64\" Name=\"v\" format=\"ascii\">\n1 NaN 3\n</DataArray>\n"
      "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  const Grid3D g = core::parse_vtk_result(text, "nan.vti").grids.at(0);
  CHECK(g.mask == std::vector<std::uint8_t>{0, 1, 0});
  CHECK(g.fields.find("v")->values == std::vector<double>{1, 0, 3});
}

TEST_CASE("surfaces written together come back as separate surfaces with their fields", "[vtk_reader]") {
  std::vector<TriangleSurface> surfaces(2);
  for (int s = 0; s < 2; ++s) {
    TriangleSurface& m = surfaces[s];
    m.name = "opening " + std::to_string(s);
    m.vertices = {{0.0 + s, 0, 0}, {1.0 + s, 0, 0}, {0.0 + s, 1, 0}, {1.0 + s, 1, 1}};
    m.triangles = {{0, 1, 2}, {1, 3, 2}};
    Field p{"sigma1", FieldKind::Scalar, "MPa", {10.0 + s, 11, 12, 13}};
    Field c{"stress", FieldKind::SymTensor, "MPa", {}};
    for (int t = 0; t < 2; ++t) c.values.insert(c.values.end(), {1.0 * t + s, 2, 3, 4, 5, 6});
    m.point_fields.set(p);
    m.cell_fields.set(c);
  }
  const std::string path = temp_path("walls.vtu");
  core::write_vtu(path, surfaces);
  const std::vector<TriangleSurface> r = core::read_vtu(path);
  REQUIRE(r.size() == 2);
  for (int s = 0; s < 2; ++s) {
    CHECK(r[s].name == surfaces[s].name);  // from the surface_names field data
    CHECK(r[s].vertices.size() == 4);
    REQUIRE(r[s].triangles.size() == 2);
    // Same geometry triangle by triangle (vertices may be renumbered).
    for (int t = 0; t < 2; ++t)
      for (int k = 0; k < 3; ++k)
        CHECK(r[s].vertices[r[s].triangles[t][k]] == surfaces[s].vertices[surfaces[s].triangles[t][k]]);
    const Field* p = r[s].point_fields.find("sigma1");
    REQUIRE(p);
    for (int t = 0; t < 2; ++t)
      for (int k = 0; k < 3; ++k)
        CHECK(p->values[r[s].triangles[t][k]] == surfaces[s].point_fields.find("sigma1")->values[surfaces[s].triangles[t][k]]);
    const Field* c = r[s].cell_fields.find("stress");
    REQUIRE(c);
    CHECK(c->kind == FieldKind::SymTensor);
    CHECK(c->values == surfaces[s].cell_fields.find("stress")->values);
    CHECK(r[s].cell_fields.find("surface_index") == nullptr);
  }
  std::filesystem::remove(path);
}

TEST_CASE("bad VTK files are adit::Errors naming the file and line", "[vtk_reader]") {
  CHECK_THROWS_WITH(core::read_vtk_result(temp_path("missing.vti")), Catch::Contains("missing.vti"));
  const std::string good =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 1 0 0 0 0\" "
      "Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 1 0 0 0 0\">\n<PointData>\n"
      "<DataArray type=\"Float64\" Name=\"v\" format=\"ascii\">\n1 2\n</DataArray>\n"
      "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
  CHECK(core::parse_vtk_result(good, "g.vti").grids.at(0).fields.find("v")->values == std::vector<double>{1, 2});
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("1 2", "1 x"), "g.vti"), Catch::Contains("g.vti:7") && Catch::Contains("x"));
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("1 2", "1 2 3"), "g.vti"), Catch::Contains("3 values, expected 2"));
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("ascii", "binary"), "g.vti"), Catch::Contains("g.vti:7") && Catch::Contains("base64"));
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("ascii", "hex"), "g.vti"), Catch::Contains("format 'hex'"));
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("</PointData>", "</Pointdata>"), "g.vti"), Catch::Contains("g.vti:9"));
  CHECK_THROWS_WITH(core::parse_vtk_result(replaced("ImageData\"", "PolyData\""), "g.vti"), Catch::Contains("PolyData"));
  CHECK_THROWS_AS(core::parse_vtk_result("", "empty.vti"), Error);
  CHECK_THROWS_AS(core::parse_vtk_result(good.substr(0, good.size() / 2), "cut.vti"), Error);
}
