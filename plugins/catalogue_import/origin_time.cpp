#include "origin_time.h"

#include <cmath>
#include <cstdlib>

namespace adit::catalogue {

long long days_from_civil(long long year, unsigned month, unsigned day) {
  year -= month <= 2;
  const long long era = (year >= 0 ? year : year - 399) / 400;
  const unsigned year_of_era = static_cast<unsigned>(year - era * 400);
  const unsigned day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const unsigned day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + static_cast<long long>(day_of_era) - 719468;
}

namespace {

bool whole(double v) {
  return std::isfinite(v) && std::floor(v) == v;
}

unsigned days_in_month(long long year, unsigned month) {
  static const unsigned days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : days[month - 1];
}

}  // namespace

std::optional<double> epoch_seconds(double year, double month, double day, double hour,
                                    double minute, double second, std::string& problem) {
  if (!whole(year) || year < 1000 || year > 9999)
    problem = "year " + std::to_string(year) + " is not a year";
  else if (!whole(month) || month < 1 || month > 12)
    problem = "month must be 1 to 12";
  else if (!whole(day) || day < 1 ||
           day > days_in_month(static_cast<long long>(year), static_cast<unsigned>(month)))
    problem = "day is not in that month";
  else if (!whole(hour) || hour < 0 || hour > 23)
    problem = "hour must be 0 to 23";
  else if (!whole(minute) || minute < 0 || minute > 59)
    problem = "minute must be 0 to 59";
  else if (!std::isfinite(second) || second < 0 || second >= 61)
    problem = "second must be 0 to below 61";
  else {
    const long long days = days_from_civil(
        static_cast<long long>(year), static_cast<unsigned>(month), static_cast<unsigned>(day));
    return static_cast<double>(days) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
  }
  return std::nullopt;
}

std::optional<double> parse_iso_time(const std::string& text, std::string& problem) {
  // Fields: year, month, day, then optionally hour, minute, second.
  double parts[6] = {0, 0, 0, 0, 0, 0};
  const char* p = text.c_str();
  int count = 0;
  static const char separators[6] = {'-', '-', 'T', ':', ':', '\0'};
  while (count < 6) {
    char* end = nullptr;
    const bool seconds = count == 5;
    parts[count] = seconds ? std::strtod(p, &end) : static_cast<double>(std::strtol(p, &end, 10));
    if (end == p || (*p == '-' || *p == '+')) break;
    ++count;
    p = end;
    if (count == 6 || *p == '\0' || *p == 'Z') break;
    const char want = separators[count - 1];
    const bool ok = *p == want || (want == '-' && *p == '/') || (want == 'T' && *p == ' ');
    if (!ok) break;
    ++p;
  }
  if (*p == 'Z') ++p;
  if (count < 3 || count == 4 || *p != '\0') {
    problem = "'" + text + "' is not a date and time like 2016-10-26T03:15:35.8";
    return std::nullopt;
  }
  return epoch_seconds(parts[0], parts[1], parts[2], parts[3], parts[4], parts[5], problem);
}

}  // namespace adit::catalogue
