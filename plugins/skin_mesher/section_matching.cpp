#include "section_matching.h"

#include <adit/meshing/polyline_tools.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::skin {

using namespace adit::meshing;

bool same_direction(const std::vector<Vec3>& a, const std::vector<Vec3>& b, bool closed) {
  if (closed) return dot(newell_normal(a), newell_normal(b)) >= 0;
  const double straight = norm(a.front() - b.front()) + norm(a.back() - b.back());
  const double crossed = norm(a.front() - b.back()) + norm(a.back() - b.front());
  return straight <= crossed;
}

namespace {

std::vector<Vec3> reversed(const std::vector<Vec3>& p, bool closed) {
  std::vector<Vec3> r(p.rbegin(), p.rend());
  if (closed) std::rotate(r.begin(), r.end() - 1, r.end());  // keep vertex 0 first
  return r;
}

// The point at a fraction of an open chain.
Vec3 open_point(const std::vector<Vec3>& p, double t) {
  const double target = t * chain_length(p, false);
  double s = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double len = norm(p[i + 1] - p[i]);
    if (s + len >= target) return p[i] + (len > 0 ? std::clamp((target - s) / len, 0.0, 1.0) : 0.0) * (p[i + 1] - p[i]);
    s += len;
  }
  return p.back();
}

}  // namespace

std::vector<Vec3> match_to(const std::vector<Vec3>& previous, const std::vector<Vec3>& next_in, bool closed) {
  const std::vector<Vec3> next = same_direction(previous, next_in, closed) ? next_in : reversed(next_in, closed);
  std::vector<Vec3> out;
  if (!closed) {
    for (double f : vertex_fractions(previous, false)) out.push_back(open_point(next, f));
    return out;
  }
  const std::vector<double> fractions = vertex_fractions(previous);
  // Point at a fraction of next's perimeter by binary search (cumulative
  // lengths), so matching long sections stays fast.
  const std::vector<double> at = vertex_fractions(next);
  auto point = [&](double t) {
    t -= std::floor(t);
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), t) - at.begin()) - 1;
    const double end = i + 1 < at.size() ? at[i + 1] : 1.0;
    const Vec3 a = next[i], b = next[(i + 1) % next.size()];
    return end > at[i] ? a + ((t - at[i]) / (end - at[i])) * (b - a) : a;
  };
  // Candidate start offsets: each of next's vertices and a fine even sweep.
  std::vector<double> starts = vertex_fractions(next);
  const int sweep = static_cast<int>(4 * previous.size());
  for (int k = 0; k < sweep; ++k) starts.push_back(static_cast<double>(k) / sweep);
  double best = std::numeric_limits<double>::infinity(), best_start = 0;
  for (double s : starts) {
    double cost = 0;
    for (std::size_t k = 0; k < previous.size() && cost < best; ++k) {
      const Vec3 d = point(s + fractions[k]) - previous[k];
      cost += dot(d, d);
    }
    if (cost < best) {
      best = cost;
      best_start = s;
    }
  }
  for (double f : fractions) out.push_back(point(best_start + f));
  return out;
}

}  // namespace adit::skin
