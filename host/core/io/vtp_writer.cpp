#include "core/io/vtp_writer.h"

#include "core/io/finite_values.h"
#include "core/io/string_output.h"
#include "core/model/atomic_write.h"

#include <adit/viz/contour_bands.h>

#include <adit/error.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace adit::core {
namespace {

Vec3 unit(Vec3 v) {
  const double length = norm(v);
  return length > 0 ? (1.0 / length) * v : Vec3{0, 0, 0};
}

void check_indices(const RenderMesh& m, const std::string& what) {
  for (std::size_t n = 0; n < m.indices.size(); ++n)
    if (m.indices[n] >= m.positions.size())
      throw Error(what + ": index " + std::to_string(m.indices[n]) + " at " + std::to_string(n) + " but only " +
                  std::to_string(m.positions.size()) + " points");
}

std::vector<Vec3> normals_of(const RenderMesh& m, bool triangles) {
  if (m.normals.size() == m.positions.size()) return m.normals;
  std::vector<Vec3> normals(m.positions.size(), Vec3{0, 0, 0});
  if (!triangles) return normals;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Vec3 n = cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    for (auto v : {a, b, c}) normals[v] = normals[v] + n;
  }
  for (Vec3& n : normals) n = unit(n);
  return normals;
}

struct Part {
  const RenderMesh* mesh;
  bool triangles;
  int id;
};

// Each cell's contour interval: a banded triangle lies within one, so the
// mean of its corner values names it even where a corner sits on a level.
void append_bands(const Part& part, bool banded, const viz::ContourLevels& levels, std::vector<std::int32_t>& band) {
  const RenderMesh& mesh = *part.mesh;
  const std::size_t per_cell = part.triangles ? 3 : 2;
  for (std::size_t n = 0; n + per_cell <= mesh.indices.size(); n += per_cell) {
    if (!banded || mesh.scalars.size() != mesh.positions.size()) {
      band.push_back(-1);
      continue;
    }
    const double mean = (double(mesh.scalars[mesh.indices[n]]) + mesh.scalars[mesh.indices[n + 1]] +
                         mesh.scalars[mesh.indices[n + 2]]) / 3.0;
    band.push_back(levels.band_of(mean));
  }
}

}  // namespace

RenderMesh expand_glyphs(const GlyphSet& glyphs) {
  const RenderMesh& shape = glyphs.shape;
  check_indices(shape, "glyph shape");
  const std::vector<Vec3> shape_normals = normals_of(shape, true);
  RenderMesh out;
  out.opacity = shape.opacity;
  out.positions.reserve(shape.positions.size() * glyphs.instances.size());
  for (const GlyphInstance& g : glyphs.instances) {
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    const Vec3 &a0 = g.axes[0], &a1 = g.axes[1], &a2 = g.axes[2];
    // Columns of the inverse transpose, up to the factor 1 / det (sign kept).
    const double det = dot(a0, cross(a1, a2));
    const double sign = det < 0 ? -1.0 : 1.0;
    const Vec3 c0 = cross(a1, a2), c1 = cross(a2, a0), c2 = cross(a0, a1);
    for (std::size_t v = 0; v < shape.positions.size(); ++v) {
      const Vec3 p = shape.positions[v], n = shape_normals[v];
      out.positions.push_back(g.origin + p.x * a0 + p.y * a1 + p.z * a2);
      out.normals.push_back(unit(sign * (n.x * c0 + n.y * c1 + n.z * c2)));
      out.scalars.push_back(g.scalar);
    }
    for (std::size_t n = 0; n + 2 < shape.indices.size(); n += 3) {
      // A mirroring frame would turn the faces inside out: swap the winding.
      const std::uint32_t a = shape.indices[n], b = shape.indices[n + 1], c = shape.indices[n + 2];
      if (det < 0) out.indices.insert(out.indices.end(), {base + a, base + c, base + b});
      else out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
    }
  }
  return out;
}

void write_vtp(const RenderGeometry& geometry, std::ostream& out, const ResultMetadata& metadata,
               VtkEncoding encoding, int bands) {
  std::vector<RenderMesh> expanded;
  expanded.reserve(geometry.glyph_sets.size());
  for (const GlyphSet& g : geometry.glyph_sets) expanded.push_back(expand_glyphs(g));

  std::vector<Part> polys, lines;
  const int mesh_count = static_cast<int>(geometry.triangle_meshes.size());
  int id = 0;
  for (std::size_t n = 0; n < geometry.triangle_meshes.size(); ++n) {
    check_indices(geometry.triangle_meshes[n], "triangle mesh " + std::to_string(n));
    polys.push_back({&geometry.triangle_meshes[n], true, id++});
  }
  for (const RenderMesh& m : expanded) polys.push_back({&m, true, id++});
  for (std::size_t n = 0; n < geometry.line_sets.size(); ++n) {
    check_indices(geometry.line_sets[n], "line set " + std::to_string(n));
    lines.push_back({&geometry.line_sets[n], false, id++});
  }

  // Points: every part's in order, lines after polys.
  std::vector<const Part*> parts;
  for (const Part& p : polys) parts.push_back(&p);
  for (const Part& p : lines) parts.push_back(&p);
  std::size_t points = 0, poly_count = 0, line_count = 0;
  for (const Part* p : parts) points += p->mesh->positions.size();
  for (const Part& p : polys) poly_count += p.mesh->indices.size() / 3;
  for (const Part& p : lines) line_count += p.mesh->indices.size() / 2;
  const std::string scalar_name = geometry.scalar_name.empty() ? std::string("scalar") : geometry.scalar_name;
  if (!std::isfinite(geometry.scalar_min) || !std::isfinite(geometry.scalar_max))
    throw Error("the scalar range is not finite");

  VtkArrayWriter arrays(encoding);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" " << arrays.file_attributes() << ">\n<PolyData>\n";
  std::vector<std::string> part_names;
  for (std::size_t n = 0; n < geometry.triangle_meshes.size(); ++n) part_names.push_back("triangle mesh " + std::to_string(n));
  for (std::size_t n = 0; n < geometry.glyph_sets.size(); ++n) part_names.push_back("glyph set " + std::to_string(n));
  for (std::size_t n = 0; n < geometry.line_sets.size(); ++n) part_names.push_back("line set " + std::to_string(n));
  std::vector<StringArray> extra = {{"part_names", part_names}};
  if (!geometry.scalar_unit.empty()) extra.push_back({"scalar_unit", {geometry.scalar_unit}});
  std::optional<viz::ContourLevels> levels;
  if (bands > 0) levels.emplace(geometry.scalar_min, geometry.scalar_max, bands);
  std::ostringstream field_data;
  write_field_data(field_data, metadata, extra);
  std::string fields = field_data.str();
  // The suggested colour range beside the metadata, as before.
  std::ostringstream range;
  range << "<DataArray type=\"Float32\" Name=\"scalar_range\" NumberOfTuples=\"2\" format=\"ascii\">"
        << geometry.scalar_min << " " << geometry.scalar_max << "</DataArray>\n";
  if (levels) {
    range << "<DataArray type=\"Float64\" Name=\"" << xml_escape(scalar_name) << "_band_levels\" NumberOfTuples=\""
          << levels->levels().size() << "\" format=\"ascii\">";
    range.precision(9);
    for (double level : levels->levels()) range << level << (level == levels->levels().back() ? "" : " ");
    range << "</DataArray>\n";
  }
  fields.insert(fields.rfind("</FieldData>"), range.str());
  out << fields << "<Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << line_count
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << poly_count << "\">\n";

  std::vector<float> scalars, normals;
  std::vector<double> xyz;
  scalars.reserve(points);
  for (const Part* p : parts)
    for (std::size_t v = 0; v < p->mesh->positions.size(); ++v) {
      const float s = v < p->mesh->scalars.size() ? p->mesh->scalars[v] : 0.0f;
      if (!std::isfinite(s))
        throw Error("point field '" + scalar_name + "' is " + (std::isnan(s) ? "NaN" : "infinite") + " at point " +
                    std::to_string(scalars.size()));
      scalars.push_back(s);
    }
  for (const Part* p : parts)
    for (const Vec3& n : normals_of(*p->mesh, p->triangles))
      normals.insert(normals.end(), {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
  // Double precision keeps mine coordinates (millions of metres) to the mm.
  for (const Part* p : parts)
    for (const Vec3& v : p->mesh->positions) xyz.insert(xyz.end(), {v.x, v.y, v.z});
  require_finite(xyz, 3, "a point coordinate", "point");

  out << "<PointData Scalars=\"" << xml_escape(scalar_name) << "\" Normals=\"Normals\">\n";
  arrays.write(out, scalar_name, 1, scalars);
  arrays.write(out, "Normals", 3, normals);
  out << "</PointData>\n";

  // Cell data follows VTK's cell order: verts, lines, strips, polys.
  std::vector<std::int32_t> part, band;
  std::vector<float> opacity;
  for (const std::vector<Part>* group : {&lines, &polys})
    for (const Part& p : *group) {
      const std::size_t cells = p.mesh->indices.size() / (p.triangles ? 3 : 2);
      part.insert(part.end(), cells, p.id);
      opacity.insert(opacity.end(), cells, p.mesh->opacity);
      if (levels) append_bands(p, p.triangles && p.id < mesh_count, *levels, band);
    }
  out << "<CellData Scalars=\"part\">\n";
  arrays.write(out, "part", 1, part);
  arrays.write(out, "opacity", 1, opacity);
  if (levels) arrays.write(out, scalar_name + "_band", 1, band);
  out << "</CellData>\n<Points>\n";
  arrays.write(out, "", 3, xyz);
  out << "</Points>\n";

  auto cells = [&](const char* tag, const std::vector<Part>& group, std::size_t first_point, std::size_t per_cell) {
    std::vector<std::int64_t> connectivity, offsets;
    std::size_t base = first_point;
    for (const Part& p : group) {
      for (std::size_t n = 0; n + per_cell <= p.mesh->indices.size(); n += per_cell) {
        for (std::size_t c = 0; c < per_cell; ++c)
          connectivity.push_back(static_cast<std::int64_t>(base + p.mesh->indices[n + c]));
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      }
      base += p.mesh->positions.size();
    }
    out << "<" << tag << ">\n";
    arrays.write(out, "connectivity", 1, connectivity);
    arrays.write(out, "offsets", 1, offsets);
    out << "</" << tag << ">\n";
  };
  std::size_t poly_points = 0;
  for (const Part& p : polys) poly_points += p.mesh->positions.size();
  cells("Lines", lines, poly_points, 2);
  cells("Polys", polys, 0, 3);
  out << "</Piece>\n</PolyData>\n";
  arrays.write_appended(out);
  out << "</VTKFile>\n";
}

void write_vtp_file(const RenderGeometry& geometry, const std::string& path, const ResultMetadata& metadata,
                    VtkEncoding encoding, int bands) {
  StringOutput out;
  try {
    write_vtp(geometry, out, metadata, encoding, bands);
  } catch (const Error& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
  atomic_write(path, out.take());
}

}  // namespace adit::core
