// ISO times to seconds since the epoch and back, against glibc's timegm.
#include "core/seismic/event_time.h"

#include <catch2/catch.hpp>

#include <ctime>

using namespace adit::core::seismic;

namespace {
double utc(int year, int month, int day, int hour, int minute, int second) {
  std::tm t{};
  t.tm_year = year - 1900;
  t.tm_mon = month - 1;
  t.tm_mday = day;
  t.tm_hour = hour;
  t.tm_min = minute;
  t.tm_sec = second;
  return static_cast<double>(timegm(&t));
}
}  // namespace

TEST_CASE("origin times parse and format as ISO 8601 UTC") {
  CHECK(parse_time("2016-10-26T03:15:35.882").value() ==
        Approx(utc(2016, 10, 26, 3, 15, 35) + 0.882));
  CHECK(parse_time("2016-10-26 03:15").value() == utc(2016, 10, 26, 3, 15, 0));
  CHECK(parse_time("2000-02-29").value() == utc(2000, 2, 29, 0, 0, 0));
  CHECK(parse_time("1477451735").value() == 1477451735.0);
  CHECK_FALSE(parse_time("2016-13-01"));
  CHECK_FALSE(parse_time("yesterday"));
  CHECK(format_time(utc(2016, 10, 26, 3, 15, 35) + 0.882) == "2016-10-26T03:15:35.882");
  CHECK(format_time(utc(1969, 12, 31, 23, 59, 59)) == "1969-12-31T23:59:59.000");
  for (double t : {0.0, 951782400.0, 1477451735.25, 4102444800.0})
    CHECK(parse_time(format_time(t)).value() == Approx(t).margin(1e-3));
}
