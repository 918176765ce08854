#include <adit/interpolation/scattered_data.h>

#include <adit/error.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace adit::interpolation {

namespace {
constexpr double kDuplicateTolerance = 1e-9;  // of the extent

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}
}  // namespace

std::string point_text(const Vec3& p) { return "(" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ")"; }

ScatteredData prepare_data(const std::string& component, const std::vector<Vec3>& points,
                           const std::vector<double>& values, std::size_t min_points, Progress& progress) {
  progress.report(0.0, "checking points");
  if (points.size() != values.size())
    throw Error(component + ": " + std::to_string(points.size()) + " points but " + std::to_string(values.size()) +
                " values");
  if (points.size() < min_points)
    throw Error(component + ": needs at least " + std::to_string(min_points) + " points, got " +
                std::to_string(points.size()));
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -1.0 * lo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(component + ": point " + std::to_string(i) + " has a coordinate that is not finite");
    if (!std::isfinite(values[i]))
      throw Error(component + ": the value at point " + std::to_string(i) + " " + point_text(p) + " is not finite");
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  ScatteredData data;
  data.values = values;
  if (!points.empty()) {
    data.centre = 0.5 * (lo + hi);
    data.extent = distance(lo, hi);
  }
  std::vector<Vec3> local(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) local[i] = points[i] - data.centre;
  auto search = std::make_shared<NeighbourSearch>(std::move(local));
  progress.check();

  const double tolerance = kDuplicateTolerance * data.extent;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i % 4096 == 0) {
      progress.check();
      progress.report(static_cast<double>(i) / points.size(), "checking points");
    }
    for (const Neighbour& n : search->nearest(search->points()[i], 2)) {
      if (n.index == i || n.squared_distance > tolerance * tolerance) continue;
      const std::size_t a = std::min(i, n.index), b = std::max(i, n.index);
      throw Error(component + ": points " + std::to_string(a) + " and " + std::to_string(b) + " coincide at " +
                  point_text(points[a]) + " (values " + number(values[a]) + " and " + number(values[b]) +
                  "); remove one of them");
    }
  }
  data.search = std::move(search);
  return data;
}

double mean_nearest_spacing(const NeighbourSearch& search) {
  if (search.size() < 2) return 0.0;
  double sum = 0;
  for (std::size_t i = 0; i < search.size(); ++i) {
    const std::vector<Neighbour> found = search.nearest(search.points()[i], 2);
    sum += std::sqrt(found.back().squared_distance);
  }
  return sum / static_cast<double>(search.size());
}

}  // namespace adit::interpolation
