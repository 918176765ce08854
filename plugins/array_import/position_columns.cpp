#include "position_columns.h"

#include <adit/error.h>

#include <cmath>
#include <optional>

namespace adit::array {
namespace {

const std::array<std::vector<std::string>, 3>& axis_names() {
  static const std::array<std::vector<std::string>, 3> names = {
      std::vector<std::string>{"x", "easting", "east", "e"},
      std::vector<std::string>{"y", "northing", "north", "n"},
      std::vector<std::string>{"z", "elevation", "elev", "up", "rl"}};
  return names;
}

std::vector<std::string> with_prefix(const std::string& prefix, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back(prefix + n);
  return out;
}

}  // namespace

Vec3 PositionColumns::read(std::size_t row, NanCounter& nan) const {
  Vec3 p{nan.read(row, column[0]), nan.read(row, column[1]), nan.read(row, column[2])};
  if (z_is_depth) p.z = -p.z;
  return p;
}

std::string PositionColumns::describe(const Table& table) const {
  const auto q = [&](int a) { return "'" + table.header[column[a]] + "'"; };
  return "x <- " + q(0) + ", y <- " + q(1) + ", z <- " + (z_is_depth ? "-" + q(2) + " (depth down)" : q(2));
}

PositionColumns find_position(const Table& table, const std::vector<std::string>& prefixes,
                              const std::string& what) {
  for (const std::string& prefix : prefixes) {
    PositionColumns found;
    std::optional<std::size_t> axes[3];
    for (int a = 0; a < 3; ++a) axes[a] = find_column(table, with_prefix(prefix, axis_names()[a]));
    if (!axes[2]) {
      axes[2] = find_column(table, with_prefix(prefix, {"depth", "tvd"}));
      found.z_is_depth = axes[2].has_value();
    }
    if (!axes[0] || !axes[1] || !axes[2]) continue;
    for (int a = 0; a < 3; ++a) found.column[a] = *axes[a];
    return found;
  }
  std::string looked;
  for (const std::string& prefix : prefixes)
    looked += (looked.empty() ? "" : ", ") + (prefix.empty() ? std::string("x/y/z") : prefix + "_x/y/z");
  throw Error(table.path + ":" + std::to_string(table.header_line) + ": no " + what +
              " coordinate columns in the header (looked for " + looked +
              ", or easting/northing/elevation, or depth)");
}

}  // namespace adit::array
