#include "core/mesh/boundary_conform.h"

#include "core/mesh/surface_edges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace adit::core {

namespace {


struct Projection {
  double param = 0;     // arc length along the closed polyline
  double distance = 0;  // from the polyline
};

struct Chain {
  std::vector<Vec3> points;
  std::vector<double> start;  // arc length at each point
  double total = 0;
  bool closed = true;

  explicit Chain(const Polyline& p) : points(p.points), closed(p.closed) {
    double s = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      start.push_back(s);
      if (i + 1 < points.size() || closed) s += norm(points[(i + 1) % points.size()] - points[i]);
    }
    total = s;
  }
  std::size_t segments() const { return closed ? points.size() : points.size() - 1; }
  Projection project(Vec3 p) const {
    Projection best{0, std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < segments(); ++i) {
      const Vec3 a = points[i], b = points[(i + 1) % points.size()];
      const double len2 = dot(b - a, b - a);
      const double t = len2 > 0 ? std::clamp(dot(p - a, b - a) / len2, 0.0, 1.0) : 0.0;
      const double d = norm(a + t * (b - a) - p);
      if (d < best.distance) best = {start[i] + t * std::sqrt(len2), d};
    }
    return best;
  }
};

struct Candidate {
  double param;
  Vec3 point;
  long long node;  // built node index, or -1 for a polyline vertex
};

}  // namespace

Polyline conform_boundary(const Polyline& boundary, const TriangleSurface& built, double tolerance,
                          double element_size) {
  Polyline out{boundary.name, boundary.layer, {}, boundary.closed};
  if (boundary.points.size() < 2) return boundary;
  const Chain chain(boundary);
  if (!(chain.total > 0)) return boundary;

  // Open edges of the built surface that lie along the polyline.
  std::map<std::uint32_t, double> node_param;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> along;
  for (const OpenEdge& e : open_edges(built)) {
    const Vec3 a = built.vertices[e.from], b = built.vertices[e.to];
    const Projection pa = chain.project(a), pb = chain.project(b), pm = chain.project(0.5 * (a + b));
    if (std::max({pa.distance, pb.distance, pm.distance}) > tolerance) continue;
    node_param[e.from] = pa.param;
    node_param[e.to] = pb.param;
    along.emplace_back(e.from, e.to);
  }
  // Arc-length intervals those edges cover (the shorter way round).
  auto covered = [&](double s) {
    for (const auto& [u, v] : along) {
      double a = node_param[u], b = node_param[v];
      if (a > b) std::swap(a, b);
      if (chain.closed && b - a > chain.total / 2) {
        if (s >= b || s <= a) return true;
      } else if (s > a && s < b) {
        return true;
      }
    }
    return false;
  };
  std::vector<Candidate> candidates;
  for (const auto& [node, s] : node_param) candidates.push_back({s, built.vertices[node], node});
  const double near = std::min(tolerance, 0.3 * element_size);
  for (std::size_t i = 0; i < boundary.points.size(); ++i) {
    const Vec3 p = boundary.points[i];
    if (covered(chain.start[i])) continue;
    bool at_node = false;
    for (const auto& [node, s] : node_param) at_node = at_node || norm(built.vertices[node] - p) <= near;
    if (!at_node) candidates.push_back({chain.start[i], p, -1});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.param < b.param; });
  auto is_along = [&](long long u, long long v) {
    if (u < 0 || v < 0) return false;
    for (const auto& [a, b] : along) {
      if ((a == u && b == v) || (a == v && b == u)) return true;
    }
    return false;
  };
  // Emit, splitting stretches that run along nothing built.
  const std::size_t n = candidates.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Candidate& c = candidates[i];
    out.points.push_back(c.point);
    if (!boundary.closed && i + 1 == n) break;
    const Candidate& d = candidates[(i + 1) % n];
    if (is_along(c.node, d.node) || !(element_size > 0)) continue;
    const double len = norm(d.point - c.point);
    const int parts = std::max(1, static_cast<int>(std::ceil(len / element_size - 1e-9)));
    for (int k = 1; k < parts; ++k) out.points.push_back(c.point + (static_cast<double>(k) / parts) * (d.point - c.point));
  }
  return out;
}

}  // namespace adit::core
