#include "nurbs.h"

#include <adit/error.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace adit::dxf {

namespace {

struct Homogeneous {
  double x, y, z, w;
};

double weight(const NurbsCurve& c, std::size_t i) { return c.weights.empty() ? 1.0 : c.weights[i]; }

// Distance from p to the segment a-b.
double distance_to_segment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a, ap = p - a;
  const double len2 = dot(ab, ab);
  double s = len2 > 0 ? dot(ap, ab) / len2 : 0;
  s = std::clamp(s, 0.0, 1.0);
  const Vec3 d = ap - s * ab;
  return norm(d);
}

class Sampler {
 public:
  Sampler(const NurbsCurve& curve, const ArcSampling& sampling, std::size_t max_points)
      : curve_(curve), tolerance_(sampling.tolerance), max_points_(max_points) {
    // Pieces per span: the initial split times 2^depth stays within max_segments.
    initial_ = std::max(1, curve.degree);
    const int limit = std::max(sampling.max_segments, initial_);
    while ((initial_ << (max_depth_ + 1)) <= limit && max_depth_ < 30) ++max_depth_;
  }

  std::vector<Vec3> run() {
    const std::size_t p = static_cast<std::size_t>(curve_.degree), n = curve_.control.size();
    double a = curve_.knots[p];
    emit(nurbs_point(curve_, a));
    for (std::size_t k = p + 1; k <= n; ++k) {
      const double b = curve_.knots[k];
      if (!(b > a)) continue;  // repeated knot: no span
      Vec3 pa = nurbs_point(curve_, a);
      for (int i = 1; i <= initial_; ++i) {
        const double u = i == initial_ ? b : a + (b - a) * i / initial_;
        const Vec3 pu = nurbs_point(curve_, u);
        refine(a + (b - a) * (i - 1) / initial_, pa, u, pu, 0);
        pa = pu;
      }
      a = b;
    }
    return std::move(points_);
  }

 private:
  void emit(Vec3 p) {
    if (points_.size() >= max_points_)
      throw Error("the curve needs more than " + std::to_string(max_points_) + " points at this tolerance");
    points_.push_back(p);
  }
  // Adds the points after pa up to and including pb.
  void refine(double a, Vec3 pa, double b, Vec3 pb, int depth) {
    if (depth < max_depth_ && tolerance_ > 0) {
      double deviation = 0;
      std::array<Vec3, 3> inner;
      for (int q = 1; q <= 3; ++q) {
        inner[q - 1] = nurbs_point(curve_, a + (b - a) * q / 4);
        deviation = std::max(deviation, distance_to_segment(inner[q - 1], pa, pb));
      }
      if (deviation > tolerance_) {
        const double m = (a + b) / 2;
        refine(a, pa, m, inner[1], depth + 1);
        refine(m, inner[1], b, pb, depth + 1);
        return;
      }
    }
    emit(pb);
  }

  const NurbsCurve& curve_;
  double tolerance_;
  std::size_t max_points_;
  int initial_ = 1, max_depth_ = 0;
  std::vector<Vec3> points_;
};

}  // namespace

std::string nurbs_problem(const NurbsCurve& c) {
  if (c.degree < 1 || c.degree > kMaxSplineDegree)
    return "degree " + std::to_string(c.degree) + " is not between 1 and " + std::to_string(kMaxSplineDegree);
  const std::size_t p = static_cast<std::size_t>(c.degree), n = c.control.size();
  if (n < p + 1)
    return std::to_string(n) + " control points are too few for degree " + std::to_string(p) + " (needs " +
           std::to_string(p + 1) + ")";
  if (c.knots.size() != n + p + 1)
    return std::to_string(c.knots.size()) + " knots, but " + std::to_string(n) + " control points of degree " +
           std::to_string(p) + " need " + std::to_string(n + p + 1);
  if (!c.weights.empty() && c.weights.size() != n)
    return std::to_string(c.weights.size()) + " weights for " + std::to_string(n) + " control points";
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    if (!std::isfinite(c.knots[i])) return "knot " + std::to_string(i + 1) + " is not a finite number";
    if (i && c.knots[i] < c.knots[i - 1])
      return "knots decrease at knot " + std::to_string(i + 1) + " (knots must be non-decreasing)";
  }
  if (!(c.knots[n] > c.knots[p])) return "the knots leave the curve no parameter range";
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(c, i);
    if (!(w > 0) || !std::isfinite(w)) return "weight " + std::to_string(i + 1) + " is not a positive number";
    const Vec3 q = c.control[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      return "control point " + std::to_string(i + 1) + " is not finite";
  }
  return "";
}

Vec3 nurbs_point(const NurbsCurve& c, double u) {
  const std::size_t p = static_cast<std::size_t>(c.degree), n = c.control.size();
  const std::vector<double>& t = c.knots;
  u = std::clamp(u, t[p], t[n]);
  // Span k with t_k <= u < t_{k+1}; at the end, the last non-empty span.
  std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin() + p, t.begin() + n, u) - t.begin()) - 1;
  while (k > p && !(t[k] < t[k + 1])) --k;
  // de Boor on w P and w together (rational curves stay exact).
  std::array<Homogeneous, kMaxSplineDegree + 1> d;
  for (std::size_t j = 0; j <= p; ++j) {
    const std::size_t i = k - p + j;
    const double w = weight(c, i);
    d[j] = {w * c.control[i].x, w * c.control[i].y, w * c.control[i].z, w};
  }
  for (std::size_t r = 1; r <= p; ++r)
    for (std::size_t j = p; j >= r; --j) {
      const std::size_t i = k - p + j;
      const double alpha = (u - t[i]) / (t[i + p + 1 - r] - t[i]);
      d[j] = {(1 - alpha) * d[j - 1].x + alpha * d[j].x, (1 - alpha) * d[j - 1].y + alpha * d[j].y,
              (1 - alpha) * d[j - 1].z + alpha * d[j].z, (1 - alpha) * d[j - 1].w + alpha * d[j].w};
    }
  return {d[p].x / d[p].w, d[p].y / d[p].w, d[p].z / d[p].w};
}

std::vector<Vec3> nurbs_points(const NurbsCurve& curve, const ArcSampling& sampling, std::size_t max_points) {
  return Sampler(curve, sampling, max_points).run();
}

}  // namespace adit::dxf
