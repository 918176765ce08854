#include "core/conformance/imported_data_checks.h"

#include <cmath>
#include <cstring>

namespace adit::core::conformance {

namespace {

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string non_finite_point(const std::vector<Vec3>& points, const std::string& entity) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i])) return entity + ": point " + std::to_string(i) + " is not finite (NaN or infinite)";
  return {};
}

std::string field_size_problem(const FieldSet& set, std::size_t items, const std::string& entity,
                               const std::string& per) {
  for (const Field& f : set.fields) {
    if (f.values.size() != items * f.components()) {
      return entity + ": field '" + f.name + "' has " + std::to_string(f.values.size()) + " values for " +
             std::to_string(items) + " " + per + " of " + std::to_string(f.components()) + " components";
    }
  }
  return {};
}

bool same_doubles(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

bool same_fields(const FieldSet& a, const FieldSet& b) {
  if (a.fields.size() != b.fields.size()) return false;
  for (std::size_t i = 0; i < a.fields.size(); ++i) {
    const Field& x = a.fields[i];
    const Field& y = b.fields[i];
    if (x.name != y.name || x.kind != y.kind || x.unit != y.unit || !same_doubles(x.values, y.values)) return false;
  }
  return true;
}

}  // namespace

std::string find_problem(const ImportedData& data) {
  for (std::size_t i = 0; i < data.polylines.size(); ++i) {
    const Polyline& p = data.polylines[i];
    std::string problem = non_finite_point(p.points, "polyline '" + p.name + "' (#" + std::to_string(i) + ")");
    if (!problem.empty()) return problem;
  }
  for (std::size_t s = 0; s < data.surfaces.size(); ++s) {
    const TriangleSurface& surface = data.surfaces[s];
    const std::string entity = "surface '" + surface.name + "' (#" + std::to_string(s) + ")";
    std::string problem = non_finite_point(surface.vertices, entity);
    if (!problem.empty()) return problem;
    for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
      for (std::uint32_t v : surface.triangles[t]) {
        if (v >= surface.vertices.size()) {
          return entity + ": triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                 std::to_string(surface.vertices.size());
        }
      }
    }
    problem = field_size_problem(surface.point_fields, surface.vertices.size(), entity, "vertices");
    if (problem.empty()) problem = field_size_problem(surface.cell_fields, surface.triangles.size(), entity, "triangles");
    if (!problem.empty()) return problem;
  }
  for (std::size_t i = 0; i < data.point_sets.size(); ++i) {
    const PointSet& set = data.point_sets[i];
    const std::string entity = "point set '" + set.name + "' (#" + std::to_string(i) + ")";
    std::string problem = non_finite_point(set.positions, entity);
    if (problem.empty()) problem = field_size_problem(set.attributes, set.positions.size(), entity, "points");
    if (!problem.empty()) return problem;
  }
  return {};
}

std::size_t entity_count(const ImportedData& data) {
  return data.polylines.size() + data.surfaces.size() + data.point_sets.size();
}

std::string find_difference(const ImportedData& a, const ImportedData& b) {
  if (a.polylines.size() != b.polylines.size()) return "a different number of polylines";
  if (a.surfaces.size() != b.surfaces.size()) return "a different number of surfaces";
  if (a.point_sets.size() != b.point_sets.size()) return "a different number of point sets";
  for (std::size_t i = 0; i < a.polylines.size(); ++i) {
    const Polyline& x = a.polylines[i];
    const Polyline& y = b.polylines[i];
    if (x.name != y.name || x.layer != y.layer || x.closed != y.closed || !same_points(x.points, y.points))
      return "polyline #" + std::to_string(i) + " differs";
  }
  for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
    const TriangleSurface& x = a.surfaces[i];
    const TriangleSurface& y = b.surfaces[i];
    if (x.name != y.name || x.layer != y.layer || !same_points(x.vertices, y.vertices) || x.triangles != y.triangles ||
        !same_fields(x.point_fields, y.point_fields) || !same_fields(x.cell_fields, y.cell_fields))
      return "surface #" + std::to_string(i) + " differs";
  }
  for (std::size_t i = 0; i < a.point_sets.size(); ++i) {
    const PointSet& x = a.point_sets[i];
    const PointSet& y = b.point_sets[i];
    if (x.name != y.name || !same_points(x.positions, y.positions) || !same_fields(x.attributes, y.attributes))
      return "point set #" + std::to_string(i) + " differs";
  }
  if (a.length_unit != b.length_unit) return "a different length unit";
  if (a.warnings != b.warnings) return "different warnings";
  return {};
}

}  // namespace adit::core::conformance
