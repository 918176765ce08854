#include <adit/viz/axis_mapping.h>

#include <adit/error.h>

#include <cmath>
#include <map>
#include <utility>

namespace adit::viz {

AxisMapping AxisMapping::parse(const std::string& text, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error("axis mapping: unit scale must be a positive number");
  AxisMapping m;
  m.scale_ = scale;
  m.axes_ = adit::parse_file_axis_mapping(text);
  return m;
}

Vec3 AxisMapping::to_model(Vec3 p) const { return scale_ * adit::to_model(axes_, p); }

Vec3 AxisMapping::to_file(Vec3 p) const {
  const Vec3 f = adit::to_file(axes_, p);
  return {f.x / scale_, f.y / scale_, f.z / scale_};
}

bool AxisMapping::mirrors() const { return adit::mirrors(axes_); }

bool AxisMapping::is_identity() const { return scale_ == 1.0 && adit::is_identity(axes_); }

double metres_per_unit(const std::string& unit) {
  static const std::map<std::string, double> table = {
      {"m", 1.0},       {"mm", 1e-3},       {"cm", 1e-2},     {"dm", 1e-1},
      {"km", 1e3},      {"in", 0.0254},     {"ft", 0.3048},   {"yd", 0.9144},
      {"mi", 1609.344}, {"us-ft", 1200.0 / 3937.0}};
  auto it = table.find(unit);
  if (it == table.end()) throw Error("unknown length unit '" + unit + "'");
  return it->second;
}

void map_surface(TriangleSurface& surface, const AxisMapping& mapping) {
  if (mapping.is_identity()) return;
  for (Vec3& v : surface.vertices) v = mapping.to_model(v);
  if (mapping.mirrors())
    for (Triangle& t : surface.triangles) std::swap(t[1], t[2]);
}

}  // namespace adit::viz
