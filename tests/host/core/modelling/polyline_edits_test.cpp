// The pure polyline edits and the typed-coordinate parser.
#include "core/modelling/polyline_edits.h"

#include <adit/error.h>

#include <catch2/catch.hpp>

using namespace adit;
using namespace adit::core;

namespace {

PolylineSetData one(std::vector<Vec3> points, bool closed) {
  Polyline p;
  p.name = "drift";
  p.points = std::move(points);
  p.closed = closed;
  return {{p}};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("typed coordinates: spaces, commas, comments and blank lines", "[modelling][polyline]") {
  const Polyline p = parse_polyline("# contour\n0 0 100\n10, 0, 100\n\n  10;5\t100.5 \n-2.5e1 1e6 0\r\n", true, "c");
  REQUIRE(p.points.size() == 4);
  CHECK(p.points[1] == Vec3{10, 0, 100});
  CHECK(p.points[2] == Vec3{10, 5, 100.5});
  CHECK(p.points[3] == Vec3{-25, 1e6, 0});
  CHECK(p.closed);
  CHECK(p.name == "c");
  // Written back at full precision, the text reads back to the same points.
  CHECK(parse_polyline(polyline_text(p), true).points == p.points);
}

TEST_CASE("typed coordinates: errors name the line", "[modelling][polyline]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 2\n", false); }), Contains("line 2") && Contains("three"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n\n1 2 x3\n", false); }), Contains("line 3") && Contains("'x3'"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 2 3abc\n", false); }), Contains("line 2"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 nan 3\n", false); }), Contains("line 2") && Contains("finite"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 2 inf\n", false); }), Contains("line 2") && Contains("finite"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 2 1e999\n", false); }), Contains("line 2"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 2 3 4\n", false); }), Contains("line 2"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n", false); }), Contains("at least 2") && Contains("got 1"));
  CHECK_THAT(message_of([] { parse_polyline("0 0 0\n1 0 0\n", true); }), Contains("at least 3") && Contains("got 2"));
  CHECK_NOTHROW(parse_polyline("0 0 0\n1 0 0\n", false));
}

TEST_CASE("vertex edits", "[modelling][polyline]") {
  const PolylineSetData open = one({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}}, false);
  SECTION("move") {
    const PolylineSetData moved = with_vertex_moved(open, 0, 1, {11, 1, 2});
    CHECK(moved.polylines[0].points[1] == Vec3{11, 1, 2});
    CHECK(open.polylines[0].points[1] == Vec3{10, 0, 0});  // the input is a copy
    CHECK_THROWS_AS(with_vertex_moved(open, 0, 3, {0, 0, 0}), Error);
    CHECK_THROWS_AS(with_vertex_moved(open, 1, 0, {0, 0, 0}), Error);
    CHECK_THROWS_AS(with_vertex_moved(open, 0, 0, {0, NAN, 0}), Error);
  }
  SECTION("insert at the segment midpoint, after the end, or at a point") {
    CHECK(with_vertex_inserted(open, 0, 0).polylines[0].points ==
          std::vector<Vec3>{{0, 0, 0}, {5, 0, 0}, {10, 0, 0}, {10, 10, 0}});
    CHECK(with_vertex_inserted(open, 0, 2).polylines[0].points.back() == Vec3{10, 20, 0});
    const PolylineSetData closed = with_closed(open, 0, true);
    // The closing segment runs from the last vertex back to the first.
    CHECK(with_vertex_inserted(closed, 0, 2).polylines[0].points.back() == Vec3{5, 5, 0});
    CHECK(with_vertex_inserted(open, 0, 1, Vec3{3, 4, 5}).polylines[0].points[2] == Vec3{3, 4, 5});
  }
  SECTION("delete refuses to leave too few points") {
    const PolylineSetData shorter = with_vertex_deleted(open, 0, 1);
    CHECK(shorter.polylines[0].points == std::vector<Vec3>{{0, 0, 0}, {10, 10, 0}});
    CHECK_THROWS_WITH(with_vertex_deleted(shorter, 0, 0), Catch::Matchers::Contains("at least 2"));
    CHECK_THROWS_WITH(with_vertex_deleted(with_closed(open, 0, true), 0, 0), Catch::Matchers::Contains("at least 3"));
  }
  SECTION("closing needs three points") {
    CHECK(with_closed(open, 0, true).polylines[0].closed);
    CHECK_THROWS_WITH(with_closed(one({{0, 0, 0}, {1, 0, 0}}, false), 0, true), Catch::Matchers::Contains("drift"));
  }
  SECTION("add and delete polylines") {
    const PolylineSetData two = with_polyline_added(open, parse_polyline("0 0 5\n1 0 5\n", false, "b"));
    REQUIRE(two.polylines.size() == 2);
    CHECK(with_polyline_deleted(two, 0).polylines[0].name == "b");
    CHECK_THROWS_AS(with_polyline_deleted(two, 2), Error);
    Polyline bad;
    bad.points = {{0, 0, 0}};
    CHECK_THROWS_AS(with_polyline_added(open, bad), Error);
  }
}
