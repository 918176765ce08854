#include "core/model/orientation.h"

#include <adit/error.h>

#include <algorithm>
#include <cmath>

namespace adit::core {
namespace {
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }
double degrees(double radians) { return radians * 180.0 / kPi; }
}  // namespace

Vec3 enu_from_trend_plunge(TrendPlunge direction) {
  const double t = radians(direction.trend), p = radians(direction.plunge);
  // Horizontal part along the azimuth (clockwise from north), then down.
  return {std::cos(p) * std::sin(t), std::cos(p) * std::cos(t), -std::sin(p)};
}

Vec3 model_vector_from_trend_plunge(const Axes& axes, TrendPlunge direction) {
  return from_enu(axes, enu_from_trend_plunge(direction));
}

TrendPlunge trend_plunge_from_model_vector(const Axes& axes, Vec3 v) {
  Vec3 enu = to_enu(axes, v);
  const double length = norm(enu);
  if (!(length > 0)) throw Error("trend and plunge of a zero vector");
  enu = (1.0 / length) * enu;
  if (enu.z > 0) enu = -1.0 * enu;  // the downward half of the line
  TrendPlunge out;
  out.plunge = degrees(std::asin(std::min(1.0, -enu.z)));
  double trend = degrees(std::atan2(enu.x, enu.y));
  if (trend < 0) trend += 360.0;
  if (trend >= 360.0) trend -= 360.0;
  out.trend = trend;
  return out;
}

}  // namespace adit::core
