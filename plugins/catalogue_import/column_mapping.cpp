#include "column_mapping.h"

#include <adit/error.h>

#include <algorithm>
#include <cctype>

namespace adit::catalogue {

const char* role_name(Role role) {
  static const char* const names[kRoleCount] = {"time", "year",   "month",     "day",
                                                "hour", "minute", "second",    "x",
                                                "y",    "z",      "magnitude", "energy"};
  return names[static_cast<std::size_t>(role)];
}

namespace {

struct Preset {
  const char* name;
  std::array<const char*, kRoleCount> columns;  // nullptr: not named
  Vertical vertical;
};

const Preset kPresets[] = {
    {"auto", {}, Vertical::Auto},
    {"toc2me",
     {nullptr, "Year", "Month", "Day", "Hour", "minute", "second", "Easting", "Northing", "TVD",
      "MW", nullptr},
     Vertical::Down},
    {"xyz",
     {"time", nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "x", "y", "z", "magnitude",
      "energy"},
     Vertical::Up},
    {"en_depth",
     {"time", nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "easting", "northing", "depth",
      "magnitude", "energy"},
     Vertical::Down},
};

// Header names recognised per role, normalised, most specific first.
const std::vector<std::vector<std::string>>& synonyms() {
  static const std::vector<std::vector<std::string>> table = {
      {"origintime", "time", "datetime", "timestamp", "eventtime", "date"},
      {"year", "yr", "yyyy"},
      {"month", "mon", "mo"},
      {"day", "dd", "dy"},
      {"hour", "hr", "hh"},
      {"minute", "min", "mi", "mn"},
      {"second", "seconds", "sec", "secs", "ss"},
      {"x", "easting", "east", "utme", "xcoord"},
      {"y", "northing", "north", "utmn", "ycoord"},
      {"z", "elevation", "elev", "altitude", "rl", "up"},
      {"magnitude", "mag", "mw", "ml", "mb", "momentmagnitude", "localmagnitude"},
      {"energy", "seismicenergy", "radiatedenergy", "energyj", "eng"},
  };
  return table;
}
const std::vector<std::string> kDepthNames = {"depth", "tvd", "zdown", "trueverticaldepth"};

std::string header_list(const std::vector<std::string>& header) {
  std::string list;
  for (const std::string& h : header) list += (list.empty() ? "" : ", ") + ("'" + h + "'");
  return list;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.push_back(p.name);
  return names;
}

void apply_preset(const std::string& preset, ColumnRequest& request) {
  for (const Preset& p : kPresets) {
    if (preset != p.name) continue;
    for (std::size_t r = 0; r < kRoleCount; ++r)
      if (request.names[r].empty() && p.columns[r]) request.names[r] = p.columns[r];
    if (request.vertical == Vertical::Auto) request.vertical = p.vertical;
    return;
  }
  throw Error("unknown catalogue preset '" + preset + "'");
}

ColumnMap map_columns(const std::vector<std::string>& header, const ColumnRequest& request,
                      const std::string& where) {
  std::vector<std::string> keys;
  for (const std::string& h : header) keys.push_back(normalised(h));
  std::vector<bool> used(header.size(), false);
  const auto find = [&](const std::string& key) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (!used[i] && keys[i] == key) return i;
    return std::nullopt;
  };
  ColumnMap map;
  // Named columns first, so auto-detection never takes one of them.
  for (std::size_t r = 0; r < kRoleCount; ++r) {
    const std::string& name = request.names[r];
    if (name.empty()) continue;
    const std::optional<std::size_t> column = find(normalised(name));
    if (!column)
      throw Error(where + "no column '" + name + "' for " + role_name(static_cast<Role>(r)) +
                  " (parameter " + role_name(static_cast<Role>(r)) +
                  "_column or the preset); the header has " + header_list(header));
    map.column[r] = column;
    used[*column] = true;
  }
  const auto detect = [&](Role role) {
    const std::size_t r = static_cast<std::size_t>(role);
    if (map.column[r]) return;
    for (const std::string& key : synonyms()[r])
      if (const auto column = find(key)) {
        map.column[r] = column;
        used[*column] = true;
        return;
      }
  };
  for (Role role : {Role::X, Role::Y}) detect(role);
  const std::size_t z = static_cast<std::size_t>(Role::Z);
  if (map.column[z]) {
    map.z_is_depth = request.vertical == Vertical::Down ||
                     (request.vertical == Vertical::Auto &&
                      std::find(kDepthNames.begin(), kDepthNames.end(), keys[*map.column[z]]) !=
                          kDepthNames.end());
  } else {
    // z_positive = up or down says what the column holds, whatever its name.
    detect(Role::Z);
    map.z_is_depth = request.vertical == Vertical::Down;
    if (!map.column[z]) {
      for (const std::string& key : kDepthNames)
        if (const auto column = find(key)) {
          map.column[z] = column;
          used[*column] = true;
          map.z_is_depth = request.vertical != Vertical::Up;
          break;
        }
    }
  }
  static const char* const looked_for[3] = {
      "x, easting, east", "y, northing, north",
      "z, elevation, elev, rl, or depth, tvd (positive down)"};
  for (Role role : {Role::X, Role::Y, Role::Z}) {
    const std::size_t r = static_cast<std::size_t>(role);
    if (!map.column[r])
      throw Error(where + "no " + role_name(role) + " coordinate column (looked for " +
                  looked_for[r - 7] + "; name it with " + role_name(role) +
                  "_column); the header has " + header_list(header));
  }
  // Time: one column, or split. A named split column means split time.
  const bool split_named = std::any_of(request.names.begin() + 1, request.names.begin() + 7,
                                       [](const std::string& n) { return !n.empty(); });
  if (!map[Role::Time] || split_named) {
    for (Role role : {Role::Year, Role::Month, Role::Day, Role::Hour, Role::Minute, Role::Second})
      detect(role);
    // Year, month or day makes the time split; an hour or second column alone does not.
    const bool any_split = map[Role::Year] || map[Role::Month] || map[Role::Day];
    if (!any_split)
      for (std::size_t r = 1; r < 7; ++r)
        if (map.column[r] && request.names[r].empty()) {
          used[*map.column[r]] = false;
          map.column[r].reset();
        }
    if (any_split && !map[Role::Time]) {
      for (Role role : {Role::Year, Role::Month, Role::Day})
        if (!map[role])
          throw Error(where + "the origin time is split across columns but no " + role_name(role) +
                      " column was found (name it with " + role_name(role) +
                      "_column); the header has " + header_list(header));
    }
  }
  if (!map[Role::Time] && !map[Role::Year]) detect(Role::Time);
  if (map[Role::Time])  // one time column wins over split columns
    for (std::size_t r = 1; r < 7; ++r)
      if (map.column[r]) {
        used[*map.column[r]] = false;
        map.column[r].reset();
      }
  detect(Role::Magnitude);
  detect(Role::Energy);
  return map;
}

}  // namespace adit::catalogue
