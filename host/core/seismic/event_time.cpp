#include "core/seismic/event_time.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace adit::core::seismic {
namespace {

// Howard Hinnant's civil-from-days and days-from-civil algorithms.
void civil_from_days(long long z, long long& year, unsigned& month, unsigned& day) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  day = doy - (153 * mp + 2) / 5 + 1;
  month = mp < 10 ? mp + 3 : mp - 9;
  year = static_cast<long long>(yoe) + era * 400 + (month <= 2);
}

long long days_from_civil(long long year, unsigned month, unsigned day) {
  year -= month <= 2;
  const long long era = (year >= 0 ? year : year - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(year - era * 400);
  const unsigned doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

}  // namespace

std::string format_time(double seconds) {
  if (!std::isfinite(seconds)) return "none";
  const long long ms = std::llround(seconds * 1000.0);
  long long days = ms / 86'400'000;
  long long rest = ms % 86'400'000;
  if (rest < 0) {
    rest += 86'400'000;
    --days;
  }
  long long year;
  unsigned month, day;
  civil_from_days(days, year, month, day);
  char text[64];
  std::snprintf(text, sizeof text, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%03lld", year, month, day,
                rest / 3'600'000, rest / 60'000 % 60, rest / 1000 % 60, rest % 1000);
  return text;
}

std::optional<double> parse_time(const std::string& text) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, used = 0;
  double second = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2d%n", &year, &month, &day, &used) == 3) {
    const char* rest = text.c_str() + used;
    int more = 0;
    if ((*rest == 'T' || *rest == ' ') &&
        std::sscanf(rest + 1, "%2d:%2d%n", &hour, &minute, &more) == 2) {
      rest += 1 + more;
      if (*rest == ':') {
        char* end = nullptr;
        second = std::strtod(rest + 1, &end);
        if (end == rest + 1) return std::nullopt;
        rest = end;
      }
    }
    if (*rest == 'Z') ++rest;
    if (*rest != '\0' || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 ||
        minute > 59 || second < 0 || second >= 61)
      return std::nullopt;
    return static_cast<double>(
               days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day))) *
               86400.0 +
           hour * 3600.0 + minute * 60.0 + second;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace adit::core::seismic
