#include "core/io/vtk_writer.h"

#include <adit/error.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace adit::core {

namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write '" + path + "'");
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw Error("error while writing '" + path + "'");
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

// Non-finite values would make the file unreadable for some readers: NaN
// is written as VTK reads it ("nan").
void write_value(std::ostream& out, double v) {
  if (std::isnan(v)) out << "nan";
  else if (std::isinf(v)) out << (v > 0 ? "inf" : "-inf");
  else out << v;
}

void write_field(std::ostream& out, const Field& f) {
  out << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(f.name) << "\" NumberOfComponents=\""
      << f.components() << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    write_value(out, f.values[i]);
    out << ((i + 1) % f.components() == 0 ? '\n' : ' ');
  }
  out << "        </DataArray>\n";
}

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

}  // namespace

void write_vtu(const std::string& path, const std::vector<TriangleSurface>& surfaces) {
  std::size_t n_points = 0, n_cells = 0;
  for (const TriangleSurface& s : surfaces) {
    for (const Triangle& t : s.triangles)
      for (auto v : t)
        if (v >= s.vertices.size())
          throw Error("cannot write '" + path + "': surface '" + s.name + "' has a triangle with a bad vertex index");
    n_points += s.vertices.size();
    n_cells += s.triangles.size();
  }
  std::ofstream out = open_for_writing(path);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n";
  out << "      <PointData>\n";
  if (!surfaces.empty())
    for (const Field& f : surfaces[0].point_fields.fields) {
      Field all;
      if (gather(surfaces, f.name, false, all)) write_field(out, all);
    }
  out << "      </PointData>\n      <CellData>\n";
  if (!surfaces.empty())
    for (const Field& f : surfaces[0].cell_fields.fields) {
      Field all;
      if (f.name != "surface" && gather(surfaces, f.name, true, all)) write_field(out, all);
    }
  out << "        <DataArray type=\"Int32\" Name=\"surface\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < surfaces.size(); ++s)
    for (std::size_t t = 0; t < surfaces[s].triangles.size(); ++t) out << s << '\n';
  out << "        </DataArray>\n      </CellData>\n";
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const TriangleSurface& s : surfaces)
    for (const Vec3& v : s.vertices) {
      write_value(out, v.x);
      out << ' ';
      write_value(out, v.y);
      out << ' ';
      write_value(out, v.z);
      out << '\n';
    }
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t base = 0;
  for (const TriangleSurface& s : surfaces) {
    for (const Triangle& t : s.triangles) out << base + t[0] << ' ' << base + t[1] << ' ' << base + t[2] << '\n';
    base += s.vertices.size();
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= n_cells; ++c) out << 3 * c << '\n';
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < n_cells; ++c) out << "5\n";  // VTK_TRIANGLE
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  finish(out, path);
}

void write_vti(const std::string& path, const Grid3D& grid) {
  const std::size_t n = grid.point_count();
  if (grid.dims[0] < 1 || grid.dims[1] < 1 || grid.dims[2] < 1)
    throw Error("cannot write '" + path + "': grid '" + grid.name + "' has no points");
  if (!grid.mask.empty() && grid.mask.size() != n)
    throw Error("cannot write '" + path + "': grid '" + grid.name + "' mask has the wrong size");
  std::ofstream out = open_for_writing(path);
  std::ostringstream extent;
  extent << "0 " << grid.dims[0] - 1 << " 0 " << grid.dims[1] - 1 << " 0 " << grid.dims[2] - 1;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <ImageData WholeExtent=\"" << extent.str() << "\" Origin=\"" << grid.origin.x << ' ' << grid.origin.y << ' '
      << grid.origin.z << "\" Spacing=\"" << grid.spacing.x << ' ' << grid.spacing.y << ' ' << grid.spacing.z
      << "\">\n"
      << "    <Piece Extent=\"" << extent.str() << "\">\n      <PointData>\n";
  for (const Field& f : grid.fields.fields)
    if (f.size() == n && f.values.size() == n * f.components()) write_field(out, f);
  out << "        <DataArray type=\"UInt8\" Name=\"mask\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << (grid.mask.empty() ? 0 : static_cast<int>(grid.mask[i] != 0)) << '\n';
  out << "        </DataArray>\n      </PointData>\n      <CellData>\n      </CellData>\n"
      << "    </Piece>\n  </ImageData>\n</VTKFile>\n";
  finish(out, path);
}

}  // namespace adit::core
