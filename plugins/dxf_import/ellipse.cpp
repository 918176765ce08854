#include "ellipse.h"

#include <algorithm>
#include <cmath>

namespace adit::dxf {

namespace {
const double kTwoPi = 2 * std::acos(-1.0);

}  // namespace

std::string ellipse_problem(const EllipseGeometry& e) {
  const double a = norm(e.major);
  if (!(a > 0) || !std::isfinite(a)) return "major axis is zero or not finite";
  if (!(e.ratio > 0) || e.ratio > 1) return "axis ratio must be in (0, 1]";
  const Vec3 n = e.normal;
  const double nn = norm(n);
  if (!(nn > 0) || !std::isfinite(nn)) return "extrusion direction is zero";
  // The minor axis is N x major: the major axis must not lie along N.
  if (norm(cross(n, e.major)) <= 1e-12 * nn * a) return "major axis is parallel to the extrusion direction";
  if (!std::isfinite(e.start) || !std::isfinite(e.end)) return "start or end parameter is not finite";
  return "";
}

double ellipse_sweep(const EllipseGeometry& e) {
  if (e.full) return kTwoPi;
  double sweep = std::fmod(e.end - e.start, kTwoPi);
  if (sweep <= 0) sweep += kTwoPi;
  return sweep;
}

std::vector<Vec3> ellipse_points(const EllipseGeometry& e, const ArcSampling& sampling) {
  const double a = norm(e.major);
  const Vec3 n = (1.0 / norm(e.normal)) * e.normal;
  // N x major has length |major| sin(angle); re-scaled to ratio |major|.
  Vec3 minor = cross(n, e.major);
  minor = (e.ratio * a / norm(minor)) * minor;
  const double sweep = ellipse_sweep(e);
  const int minimum = e.full ? 4 : 1;
  double n_segments = minimum;
  if (sampling.tolerance > 0) {
    const double step = std::sqrt(8.0 * sampling.tolerance / a);
    n_segments = std::max(n_segments, std::ceil(sweep / step));
  }
  const int count_segments =
      static_cast<int>(std::min<double>(n_segments, std::max(sampling.max_segments, minimum)));
  const int count = e.full ? count_segments : count_segments + 1;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = e.start + sweep * k / count_segments;
    points.push_back(e.centre + std::cos(t) * e.major + std::sin(t) * minor);
  }
  return points;
}

}  // namespace adit::dxf
