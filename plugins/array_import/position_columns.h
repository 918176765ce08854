// Which three columns of a table hold a position: x/y/z, easting/northing/
// elevation, or depth positive down (z = -depth), optionally with a prefix
// for the two ends of a ray ("source_x", "receiver_easting", "rx", ...).
#pragma once

#include "table.h"

#include <adit/geometry.h>

#include <array>
#include <string>
#include <vector>

namespace adit::array {

struct PositionColumns {
  std::array<std::size_t, 3> column{};
  bool z_is_depth = false;
  bool uses(std::size_t c) const { return c == column[0] || c == column[1] || c == column[2]; }
  // The position of a row, NaN components for missing cells (counted).
  Vec3 read(std::size_t row, NanCounter& nan) const;
  std::string describe(const Table& table) const;  // "x <- 'E', y <- 'N', z <- -'depth'"
};

// `prefixes` are normalised header prefixes tried in order ("" for none,
// "source", "src", "s"...). Throws adit::Error naming the file and the
// header's line when no column of an axis is found, listing what was looked for.
PositionColumns find_position(const Table& table, const std::vector<std::string>& prefixes,
                              const std::string& what);

}  // namespace adit::array
