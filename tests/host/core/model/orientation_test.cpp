// Trend and plunge against the model's axis frame (core/model/orientation.h).
#include "core/model/orientation.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::core;

namespace {
using D = WorldDirection;
Axes axes(D x, D y, D z) { return Axes{{x, y, z}}; }
}  // namespace

TEST_CASE("trend and plunge give the geologists' directions", "[orientation]") {
  // Exact up to the rounding of sin/cos of 90 degrees (~1e-16).
  const double tol = 1e-12;
  Vec3 east = enu_from_trend_plunge({90, 0});
  CHECK(east.x == Approx(1).margin(tol));
  CHECK(east.y == Approx(0).margin(tol));
  Vec3 down = enu_from_trend_plunge({0, 90});
  CHECK(down.z == Approx(-1).margin(tol));
  Vec3 ne_down = enu_from_trend_plunge({45, 45});
  CHECK(ne_down.x == Approx(0.5).margin(tol));
  CHECK(ne_down.y == Approx(0.5).margin(tol));
  CHECK(ne_down.z == Approx(-std::sqrt(0.5)).margin(tol));

  // Back again, through a non-default model frame; an upward vector gives
  // its line's downward half.
  const Axes nwd = axes(D::North, D::West, D::Down);
  for (TrendPlunge tp : {TrendPlunge{10, 20}, TrendPlunge{200, 75}, TrendPlunge{359, 1}}) {
    const Vec3 v = model_vector_from_trend_plunge(nwd, tp);
    TrendPlunge back = trend_plunge_from_model_vector(nwd, -1.0 * v);
    CHECK(back.trend == Approx(tp.trend).margin(1e-9));
    CHECK(back.plunge == Approx(tp.plunge).margin(1e-9));
  }
}
