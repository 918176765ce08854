#include <adit/meshing/polyline_tools.h>

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::meshing {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Vec3 unit(Vec3 v, const std::string& what) {
  const double n = norm(v);
  if (!(n > 0) || !std::isfinite(n)) throw Error(what + ": direction is zero or undefined");
  return (1.0 / n) * v;
}

std::vector<Vec3> cleaned_points(const Polyline& line, double tolerance, const std::string& what) {
  std::vector<Vec3> out;
  out.reserve(line.points.size());
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const Vec3 p = line.points[i];
    if (!finite(p)) throw Error(what + ": point " + std::to_string(i + 1) + " is not a finite number");
    if (!out.empty() && norm(p - out.back()) <= tolerance) continue;
    out.push_back(p);
  }
  if (line.closed) {
    while (out.size() > 1 && norm(out.back() - out.front()) <= tolerance) out.pop_back();
  }
  return out;
}

double chain_length(const std::vector<Vec3>& points, bool closed) {
  double total = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) total += norm(points[i + 1] - points[i]);
  if (closed && points.size() > 2) total += norm(points.front() - points.back());
  return total;
}

Vec3 newell_normal(const std::vector<Vec3>& points) {
  // Relative to the first point, so large coordinates do not cancel.
  Vec3 n;
  if (points.empty()) return n;
  const Vec3 o = points.front();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 a = points[i] - o, b = points[(i + 1) % points.size()] - o;
    n = n + cross(a, b);
  }
  return n;
}

double extent(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

namespace {

double turn_angle_deg(Vec3 before, Vec3 at, Vec3 after) {
  const Vec3 a = at - before, b = after - at;
  const double na = norm(a), nb = norm(b);
  if (na == 0 || nb == 0) return 0;
  const double c = std::clamp(dot(a, b) / (na * nb), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

// Evenly spaced points on the chain pts[0..m] (exclusive of the last point).
void spread(const std::vector<Vec3>& chain, double spacing, std::vector<Vec3>& out) {
  const double length = chain_length(chain, false);
  const int segments = std::max(1, static_cast<int>(std::lround(length / spacing)));
  out.push_back(chain.front());
  std::size_t edge = 0;
  double edge_start = 0;  // arc length at chain[edge]
  for (int s = 1; s < segments; ++s) {
    const double target = length * s / segments;
    while (edge + 1 < chain.size() - 1 && edge_start + norm(chain[edge + 1] - chain[edge]) < target) {
      edge_start += norm(chain[edge + 1] - chain[edge]);
      ++edge;
    }
    const double len = norm(chain[edge + 1] - chain[edge]);
    const double t = len > 0 ? std::clamp((target - edge_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(chain[edge] + t * (chain[edge + 1] - chain[edge]));
  }
}

}  // namespace

std::vector<Vec3> resample(const std::vector<Vec3>& points, bool closed, double spacing,
                           double corner_deg) {
  const std::size_t n = points.size();
  if (n < 2 || !(spacing > 0)) return points;
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i) {
    const bool end = !closed && (i == 0 || i + 1 == n);
    if (end || (closed && turn_angle_deg(points[(i + n - 1) % n], points[i], points[(i + 1) % n]) > corner_deg) ||
        (!closed && !end && turn_angle_deg(points[i - 1], points[i], points[i + 1]) > corner_deg)) {
      corners.push_back(i);
    }
  }
  if (corners.empty()) corners.push_back(0);
  std::vector<Vec3> out;
  const std::size_t chains = closed ? corners.size() : corners.size() - 1;
  for (std::size_t c = 0; c < chains; ++c) {
    const std::size_t from = corners[c];
    const std::size_t to = closed ? corners[(c + 1) % corners.size()] : corners[c + 1];
    std::vector<Vec3> chain{points[from]};
    std::size_t i = from;
    do {
      i = (i + 1) % n;
      chain.push_back(points[i]);
    } while (i != to);
    spread(chain, spacing, out);
  }
  if (!closed) out.push_back(points.back());
  return out;
}

std::vector<double> vertex_fractions(const std::vector<Vec3>& points, bool closed) {
  std::vector<double> f(points.size(), 0.0);
  const double total = chain_length(points, closed);
  double s = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    s += norm(points[i] - points[i - 1]);
    f[i] = total > 0 ? s / total : 0;
  }
  return f;
}

std::vector<Vec3> subdivide(const std::vector<Vec3>& points, bool closed, double spacing) {
  std::vector<Vec3> out;
  const std::size_t n = points.size();
  const std::size_t edges = closed ? n : (n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec3 a = points[i], b = points[(i + 1) % n];
    const int parts = std::max(1, static_cast<int>(std::ceil(norm(b - a) / spacing - 1e-9)));
    for (int k = 0; k < parts; ++k) out.push_back(a + (static_cast<double>(k) / parts) * (b - a));
  }
  if (!closed && n > 0) out.push_back(points.back());
  return out;
}

void segment_range(const std::vector<Vec3>& points, bool closed, double& shortest, double& longest) {
  shortest = INFINITY;
  longest = 0;
  const std::size_t n = points.size();
  const std::size_t edges = closed ? n : (n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i < edges; ++i) {
    const double len = norm(points[(i + 1) % n] - points[i]);
    shortest = std::min(shortest, len);
    longest = std::max(longest, len);
  }
}

TriangleSurface tile_rings(const std::vector<std::vector<Vec3>>& rings, bool closed_rings, bool flip) {
  TriangleSurface surface;
  if (rings.empty()) return surface;
  const std::size_t m = rings.front().size();
  for (const auto& ring : rings) surface.vertices.insert(surface.vertices.end(), ring.begin(), ring.end());
  const std::size_t quads_per_ring = closed_rings ? m : m - 1;
  auto id = [m](std::size_t r, std::size_t k) { return static_cast<std::uint32_t>(r * m + k % m); };
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    surface.triangles.push_back(flip ? Triangle{a, c, b} : Triangle{a, b, c});
  };
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    for (std::size_t k = 0; k < quads_per_ring; ++k) {
      // Quad a -> b -> c -> d runs with the rings' orientation, so both
      // triangles face the same way (outward for rings counter-clockwise
      // about the stacking direction).
      const std::uint32_t a = id(r, k), b = id(r, k + 1), c = id(r + 1, k + 1), d = id(r + 1, k);
      const auto& v = surface.vertices;
      // Near-ties go to b-d, so rounding (e.g. at a large coordinate
      // offset) cannot flip the choice.
      if (norm(v[a] - v[c]) < (1 - 1e-7) * norm(v[b] - v[d])) {
        add(a, b, c);
        add(a, c, d);
      } else {
        add(a, b, d);
        add(b, c, d);
      }
    }
  }
  return surface;
}

}  // namespace adit::meshing
