#include "core/io/vtk_writer.h"

#include "core/io/finite_values.h"
#include "core/io/string_output.h"
#include "core/model/atomic_write.h"

#include <adit/error.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace adit::core {
namespace {

// Concatenates one field over every surface; false when a surface lacks it.
bool gather(const std::vector<TriangleSurface>& surfaces, const std::string& name, bool cells, Field& out) {
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const FieldSet& set = cells ? surfaces[s].cell_fields : surfaces[s].point_fields;
    const Field* f = set.find(name);
    const std::size_t items = cells ? surfaces[s].triangles.size() : surfaces[s].vertices.size();
    if (!f || f->size() != items || f->values.size() != items * f->components()) return false;
    if (s == 0) {
      out.name = f->name;
      out.kind = f->kind;
      out.unit = f->unit;
    } else if (f->kind != out.kind) {
      return false;
    }
    out.values.insert(out.values.end(), f->values.begin(), f->values.end());
  }
  return true;
}

// Builds the file in memory, then replaces the old one in one step; every
// error names the path.
template <class Build>
void write_file(const std::string& path, Build build) {
  StringOutput xml;
  try {
    build(xml);
  } catch (const Error& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
  atomic_write(path, xml.take());
}

void write_field(std::ostream& xml, VtkArrayWriter& arrays, const Field& f, const std::string& item) {
  require_finite(f, item);
  arrays.write(xml, f.name, static_cast<int>(f.components()), f.values);
}

}  // namespace

void write_vtu(const std::string& path, const std::vector<TriangleSurface>& surfaces, const ResultMetadata& metadata,
               VtkEncoding encoding) {
  write_file(path, [&](std::ostream& xml) {
    std::size_t n_points = 0, n_cells = 0;
    std::vector<std::string> names;
    for (const TriangleSurface& s : surfaces) {
      for (const Triangle& t : s.triangles)
        for (auto v : t)
          if (v >= s.vertices.size())
            throw Error("surface '" + s.name + "' has a triangle with a bad vertex index");
      n_points += s.vertices.size();
      n_cells += s.triangles.size();
      names.push_back(s.name);
    }
    VtkArrayWriter arrays(encoding);
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" " << arrays.file_attributes() << ">\n"
        << "<UnstructuredGrid>\n";
    write_field_data(xml, metadata, {{"surface_names", names}});
    xml << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n<PointData>\n";
    if (!surfaces.empty())
      for (const Field& f : surfaces[0].point_fields.fields) {
        Field all;
        if (gather(surfaces, f.name, false, all)) write_field(xml, arrays, all, "point");
      }
    xml << "</PointData>\n<CellData>\n";
    if (!surfaces.empty())
      for (const Field& f : surfaces[0].cell_fields.fields) {
        Field all;
        if (f.name != "surface_index" && gather(surfaces, f.name, true, all)) write_field(xml, arrays, all, "cell");
      }
    std::vector<std::int32_t> surface_index;
    surface_index.reserve(n_cells);
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      surface_index.insert(surface_index.end(), surfaces[s].triangles.size(), static_cast<std::int32_t>(s));
    arrays.write(xml, "surface_index", 1, surface_index);
    xml << "</CellData>\n<Points>\n";
    std::vector<double> xyz;
    xyz.reserve(3 * n_points);
    for (const TriangleSurface& s : surfaces)
      for (const Vec3& v : s.vertices) xyz.insert(xyz.end(), {v.x, v.y, v.z});
    require_finite(xyz, 3, "a vertex coordinate", "point");
    arrays.write(xml, "", 3, xyz);
    xml << "</Points>\n<Cells>\n";
    std::vector<std::int64_t> connectivity, offsets;
    std::vector<std::uint8_t> types(n_cells, 5);  // VTK_TRIANGLE
    connectivity.reserve(3 * n_cells);
    std::size_t base = 0;
    for (const TriangleSurface& s : surfaces) {
      for (const Triangle& t : s.triangles)
        for (auto v : t) connectivity.push_back(static_cast<std::int64_t>(base + v));
      base += s.vertices.size();
    }
    for (std::size_t c = 1; c <= n_cells; ++c) offsets.push_back(static_cast<std::int64_t>(3 * c));
    arrays.write(xml, "connectivity", 1, connectivity);
    arrays.write(xml, "offsets", 1, offsets);
    arrays.write(xml, "types", 1, types);
    xml << "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
    arrays.write_appended(xml);
    xml << "</VTKFile>\n";
  });
}

void write_vti(const std::string& path, const Grid3D& grid, const ResultMetadata& metadata, VtkEncoding encoding) {
  write_file(path, [&](std::ostream& xml) {
    const std::size_t n = grid.point_count();
    if (grid.dims[0] < 1 || grid.dims[1] < 1 || grid.dims[2] < 1)
      throw Error("grid '" + grid.name + "' has no points");
    if (!grid.mask.empty() && grid.mask.size() != n)
      throw Error("grid '" + grid.name + "' mask has the wrong size");
    for (double c : {grid.origin.x, grid.origin.y, grid.origin.z, grid.spacing.x, grid.spacing.y, grid.spacing.z})
      if (!std::isfinite(c)) throw Error("grid '" + grid.name + "' has an origin or spacing that is not finite");
    auto inside = [&](std::size_t i) { return !grid.mask.empty() && grid.mask[i] != 0; };
    VtkArrayWriter arrays(encoding);
    std::ostringstream extent, place;
    extent << "0 " << grid.dims[0] - 1 << " 0 " << grid.dims[1] - 1 << " 0 " << grid.dims[2] - 1;
    auto triple = [&](const char* name, Vec3 v) {
      place << name << "=\"";
      put_vtk_number(place, v.x);
      place << ' ';
      put_vtk_number(place, v.y);
      place << ' ';
      put_vtk_number(place, v.z);
      place << "\"";
    };
    triple("Origin", grid.origin);
    place << ' ';
    triple("Spacing", grid.spacing);
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"ImageData\" version=\"1.0\" " << arrays.file_attributes() << ">\n"
        << "<ImageData WholeExtent=\"" << extent.str() << "\" " << place.str() << ">\n";
    write_field_data(xml, metadata);
    xml << "<Piece Extent=\"" << extent.str() << "\">\n<PointData>\n";
    for (const Field& f : grid.fields.fields) {
      if (f.size() != n || f.values.size() != n * f.components()) continue;
      std::vector<double> holed = f.values;
      const std::size_t c = f.components();
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < c; ++k) {
          double& v = holed[i * c + k];
          if (inside(i)) v = std::numeric_limits<double>::quiet_NaN();
          else if (!std::isfinite(v))
            throw Error("field '" + f.name + "' is " + (std::isnan(v) ? "NaN" : "infinite") + " at point " +
                        std::to_string(i) + " (i j k = " + std::to_string(i % grid.dims[0]) + " " +
                        std::to_string(i / grid.dims[0] % grid.dims[1]) + " " +
                        std::to_string(i / grid.dims[0] / grid.dims[1]) + "), which is not inside an opening");
        }
      arrays.write(xml, f.name, static_cast<int>(c), holed);
    }
    std::vector<std::uint8_t> inside_opening(n, 0), ghost(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (inside(i)) {
        inside_opening[i] = 1;
        ghost[i] = kVtkHiddenPoint;
      }
    arrays.write(xml, "inside_opening", 1, inside_opening);
    arrays.write(xml, "vtkGhostType", 1, ghost);
    xml << "</PointData>\n<CellData>\n</CellData>\n</Piece>\n</ImageData>\n";
    arrays.write_appended(xml);
    xml << "</VTKFile>\n";
  });
}

}  // namespace adit::core
