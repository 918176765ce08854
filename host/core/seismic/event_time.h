// Origin times on the host side: the catalogue importers' "time" attribute
// is seconds since 1970-01-01T00:00:00 UTC; users write and read ISO 8601.
#pragma once

#include <optional>
#include <string>

namespace adit::core::seismic {

// "2016-10-26T03:15:35.882" (UTC, to the millisecond).
std::string format_time(double seconds_since_epoch);

// "2016-10-26", "2016-10-26T03:15", "2016-10-26 03:15:35.5", optional "Z";
// or a plain number of seconds since the epoch. Empty when it is neither.
std::optional<double> parse_time(const std::string& text);

}  // namespace adit::core::seismic
