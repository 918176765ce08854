// Which column of a catalogue holds what: named by the importer's
// parameters, by a preset, or found from the header's names
// (case-insensitive, units in parentheses or brackets ignored).
#pragma once

#include <adit/viz/delimited_text.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace adit::catalogue {

enum class Role { Time, Year, Month, Day, Hour, Minute, Second, X, Y, Z, Magnitude, Energy };
constexpr std::size_t kRoleCount = 12;
const char* role_name(Role role);  // "time", "year", ..., the parameter is role_name + "_column"

enum class Vertical { Auto, Up, Down };  // the z column: elevation (up) or depth (down)

// What the user asked for: a column name per role ("" = from the preset or
// the header), and whether z is depth.
struct ColumnRequest {
  std::array<std::string, kRoleCount> names;
  Vertical vertical = Vertical::Auto;
};

// Fills the roles a preset names that the request leaves empty. Presets:
// "auto" (none), "toc2me" (Year..second, Easting, Northing, TVD depth down,
// MW), "xyz" (time, x, y, z up, magnitude, energy), "en_depth" (time,
// easting, northing, depth down, magnitude, energy). Throws on another name.
void apply_preset(const std::string& preset, ColumnRequest& request);
std::vector<std::string> preset_names();

// Header names without case and units (<adit/viz/delimited_text.h>).
using viz::normalised;
using viz::unit_of;

struct ColumnMap {
  std::array<std::optional<std::size_t>, kRoleCount> column;  // header index per role
  bool z_is_depth = false;
  bool split_time() const { return column[static_cast<std::size_t>(Role::Year)].has_value(); }
  const std::optional<std::size_t>& operator[](Role r) const {
    return column[static_cast<std::size_t>(r)];
  }
};

// Resolves the request against a header. Throws adit::Error (prefixed by
// `where`, "file:line: ") when a named column is missing, a coordinate
// column cannot be found, or time is split without year, month and day.
ColumnMap map_columns(const std::vector<std::string>& header, const ColumnRequest& request,
                      const std::string& where);

}  // namespace adit::catalogue
