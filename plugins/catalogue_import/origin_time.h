// Origin times as seconds since 1970-01-01T00:00:00 UTC (the "time"
// attribute), from split calendar columns or one ISO-like text.
#pragma once

#include <optional>
#include <string>

namespace adit::catalogue {

constexpr const char* kTimeUnit = "s since 1970-01-01T00:00:00Z";

// Days from 1970-01-01 to a proleptic Gregorian date (Howard Hinnant's
// days_from_civil).
long long days_from_civil(long long year, unsigned month, unsigned day);

// Seconds since the epoch; an empty optional when a field is out of range
// (month 13, hour 24, second 61...). `problem` then says which.
std::optional<double> epoch_seconds(double year, double month, double day, double hour,
                                    double minute, double second, std::string& problem);

// "2016-10-26T03:15:35.882", "2016-10-26 03:15:35", "2016/10/26 03:15",
// "2016-10-26", with an optional trailing "Z". Empty optional when it is
// not such a text; `problem` then says why.
std::optional<double> parse_iso_time(const std::string& text, std::string& problem);

}  // namespace adit::catalogue
