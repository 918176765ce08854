#include "axis_mapping.h"

#include <adit/error.h>

#include <cctype>
#include <cmath>
#include <map>
#include <utility>

namespace adit::surface_io {

AxisMapping AxisMapping::parse(const std::string& text, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw Error("axis mapping: unit scale must be a positive number");
  AxisMapping m;
  m.scale_ = scale;
  int count = 0;
  bool used[3] = {false, false, false};
  double sign = 1;
  for (char c : text) {
    char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == ' ' || lower == ',' || lower == '\t') continue;
    if (lower == '+') continue;
    if (lower == '-') {
      sign = -sign;
      continue;
    }
    if (lower < 'x' || lower > 'z' || count == 3)
      throw Error("axis mapping '" + text + "': expected three of x, y, z with optional signs");
    int axis = lower - 'x';
    if (used[axis]) throw Error("axis mapping '" + text + "': axis " + c + " used twice");
    used[axis] = true;
    m.source_[count] = axis;
    m.sign_[count] = sign;
    sign = 1;
    ++count;
  }
  if (count != 3) throw Error("axis mapping '" + text + "': expected three axes");
  return m;
}

Vec3 AxisMapping::to_model(Vec3 p) const {
  const double f[3] = {p.x, p.y, p.z};
  return {scale_ * sign_[0] * f[source_[0]], scale_ * sign_[1] * f[source_[1]],
          scale_ * sign_[2] * f[source_[2]]};
}

Vec3 AxisMapping::to_file(Vec3 p) const {
  const double m[3] = {p.x, p.y, p.z};
  double f[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) f[source_[i]] = sign_[i] * m[i] / scale_;
  return {f[0], f[1], f[2]};
}

bool AxisMapping::mirrors() const {
  // determinant of a signed permutation: sign product times permutation parity
  int inversions = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (source_[i] > source_[j]) ++inversions;
  double det = sign_[0] * sign_[1] * sign_[2] * (inversions % 2 ? -1 : 1);
  return det < 0;
}

bool AxisMapping::is_identity() const {
  return scale_ == 1.0 && source_ == std::array<int, 3>{0, 1, 2} &&
         sign_ == std::array<double, 3>{1, 1, 1};
}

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

}  // namespace adit::surface_io
