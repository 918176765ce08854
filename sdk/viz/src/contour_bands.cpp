#include <adit/viz/contour_bands.h>

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace adit::viz {
namespace {

constexpr int kMaxPolygon = 8;  // a triangle clipped by two levels has at most 5 corners

struct Polygon {
  ContourVertex v[kMaxPolygon];
  int size = 0;
};

// Crossing of level on edge a-b, computed from the lower-valued end so both
// triangles sharing the edge get bit-identical points (no cracks).
ContourVertex crossing(const ContourVertex& a, const ContourVertex& b, double level) {
  const ContourVertex& lo = a.value <= b.value ? a : b;
  const ContourVertex& hi = a.value <= b.value ? b : a;
  const double t = (level - lo.value) / (hi.value - lo.value);
  return {lo.position + t * (hi.position - lo.position), lo.normal + t * (hi.normal - lo.normal), level};
}

// Keeps the part where sign * (value - level) >= 0 (Sutherland-Hodgman).
Polygon clip(const Polygon& in, double level, double sign) {
  Polygon out;
  for (int n = 0; n < in.size; ++n) {
    const ContourVertex& cur = in.v[n];
    const ContourVertex& next = in.v[(n + 1) % in.size];
    const bool cur_in = sign * (cur.value - level) >= 0;
    const bool next_in = sign * (next.value - level) >= 0;
    if (cur_in) out.v[out.size++] = cur;
    if (cur_in != next_in) out.v[out.size++] = crossing(cur, next, level);
  }
  return out;
}

Vec3 unit(Vec3 v) {
  const double length = std::sqrt(dot(v, v));
  return length > 0 ? (1.0 / length) * v : v;
}

}  // namespace

ContourLevels::ContourLevels(double min, double max, int count) {
  if (count < 1) throw Error("contour count must be at least 1, got " + std::to_string(count));
  if (!(std::isfinite(min) && std::isfinite(max)) || max < min)
    throw Error("contour range [" + std::to_string(min) + ", " + std::to_string(max) + "] is invalid");
  levels_.resize(count + 1);
  for (int n = 0; n <= count; ++n) levels_[n] = min + (max - min) * n / count;
  levels_[count] = max;
}

int ContourLevels::band_of(double value) const {
  const auto it = std::upper_bound(levels_.begin() + 1, levels_.end() - 1, value);
  return static_cast<int>(it - levels_.begin()) - 1;
}

void append_banded_triangle(const ContourVertex (&corner)[3], const ContourLevels& levels, RenderMesh& out) {
  double lo = corner[0].value, hi = corner[0].value;
  for (const ContourVertex& c : corner) {
    lo = std::min(lo, c.value);
    hi = std::max(hi, c.value);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  const int first = levels.band_of(lo), last = levels.band_of(hi);
  if (first == last) {
    // Wholly inside one band, as most triangles of a smooth field are.
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (const ContourVertex& c : corner) {
      out.positions.push_back(c.position);
      out.normals.push_back(unit(c.normal));
      out.scalars.push_back(static_cast<float>(c.value));
    }
    out.indices.insert(out.indices.end(), {base, base + 1, base + 2});
    return;
  }
  const auto& level = levels.levels();
  for (int band = first; band <= last; ++band) {
    Polygon piece;
    piece.size = 3;
    std::copy(std::begin(corner), std::end(corner), piece.v);
    if (band > first) piece = clip(piece, level[band], +1.0);
    if (band < last) piece = clip(piece, level[band + 1], -1.0);
    if (piece.size < 3) continue;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (int n = 0; n < piece.size; ++n) {
      out.positions.push_back(piece.v[n].position);
      out.normals.push_back(unit(piece.v[n].normal));
      out.scalars.push_back(static_cast<float>(piece.v[n].value));
    }
    for (int n = 1; n + 1 < piece.size; ++n) {
      out.indices.push_back(base);
      out.indices.push_back(base + n);
      out.indices.push_back(base + n + 1);
    }
  }
}

void append_contour_segments(const ContourVertex (&corner)[3], const ContourLevels& levels, RenderMesh& out) {
  for (double level : levels.levels()) {
    ContourVertex ends[2];
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      const ContourVertex& a = corner[e];
      const ContourVertex& b = corner[(e + 1) % 3];
      if ((a.value >= level) != (b.value >= level)) ends[found++] = crossing(a, b, level);
    }
    // A level through a corner only touches the triangle: no segment.
    if (found != 2 || ends[0].position == ends[1].position) continue;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (const ContourVertex& end : ends) {
      out.positions.push_back(end.position);
      out.normals.push_back(unit(end.normal));
      out.scalars.push_back(static_cast<float>(level));
    }
    out.indices.push_back(base);
    out.indices.push_back(base + 1);
  }
}

std::pair<double, double> finite_range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) return {0.0, 1.0};
  return {lo, hi};
}

}  // namespace adit::viz
