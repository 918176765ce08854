#include "core/model/axes.h"
#include "core/model/orientation.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace adit;
using namespace adit::core;

namespace {
Axes axes(WorldDirection x, WorldDirection y, WorldDirection z) { return Axes{{x, y, z}}; }
using D = WorldDirection;
}  // namespace

TEST_CASE("default axes are east, north, up and map identically", "[axes]") {
  Axes enu;
  CHECK(enu.xyz[0] == D::East);
  CHECK(enu.xyz[1] == D::North);
  CHECK(enu.xyz[2] == D::Up);
  CHECK(is_valid(enu));
  CHECK(is_right_handed(enu));
  CHECK(to_enu(enu, {1, 2, 3}) == Vec3{1, 2, 3});
}

TEST_CASE("a file with x=north, y=east, z=down comes into an ENU model right", "[axes]") {
  const Axes file = axes(D::North, D::East, D::Down);
  const Axes model;
  // A point 10 m north, 20 m east, 5 m deep.
  const Vec3 p = file_to_model(file, model, {10, 20, 5});
  CHECK(p == Vec3{20, 10, -5});
  CHECK(model_to_file(file, model, p) == Vec3{10, 20, 5});
  // North x east = down: also right-handed, so no winding flip.
  CHECK(is_right_handed(file));
  CHECK_FALSE(mapping_mirrors(file, model));
}

TEST_CASE("mapping between frames of different handedness mirrors", "[axes]") {
  const Axes left = axes(D::East, D::North, D::Down);
  CHECK(is_valid(left));
  CHECK_FALSE(is_right_handed(left));
  CHECK(mapping_mirrors(left, Axes{}));
  CHECK(file_to_model(left, Axes{}, {1, 2, 3}) == Vec3{1, 2, -3});
}

TEST_CASE("every valid frame round-trips through ENU", "[axes]") {
  const D all[6] = {D::East, D::North, D::Up, D::West, D::South, D::Down};
  int valid = 0;
  for (D x : all)
    for (D y : all)
      for (D z : all) {
        const Axes a = axes(x, y, z);
        if (!is_valid(a)) continue;
        ++valid;
        const Vec3 p{1.5, -2.25, 7.0};
        CHECK(from_enu(a, to_enu(a, p)) == p);
        const VerticalAxis v = vertical_axis(a);
        const Vec3 up_in_model = from_enu(a, {0, 0, 1});
        const double c[3] = {up_in_model.x, up_in_model.y, up_in_model.z};
        CHECK(c[v.index] == v.sign);
      }
  CHECK(valid == 48);  // 3! axis orders times 2^3 signs
}

TEST_CASE("invalid axes are refused", "[axes]") {
  const Axes twice = axes(D::East, D::West, D::Up);
  CHECK_FALSE(is_valid(twice));
  CHECK_THROWS_AS(to_enu(twice, {1, 0, 0}), Error);
}

TEST_CASE("direction names parse case-insensitively", "[axes]") {
  CHECK(parse_direction("North") == D::North);
  CHECK(parse_direction("down") == D::Down);
  CHECK_FALSE(parse_direction("northeast").has_value());
  CHECK(std::string(direction_name(D::South)) == "south");
}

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
