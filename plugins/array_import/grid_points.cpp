#include "array_readers.h"
#include "position_columns.h"
#include "table.h"


#include <adit/error.h>
#include <adit/viz/delimited_text.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>

namespace adit::array {
namespace {

std::string text(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// One axis of the lattice: the first coordinate, the step and the count,
// from the distinct values of the points' coordinates.
struct Axis {
  double first = 0, step = 1;
  int count = 1;
};

// A lattice axis through `nodes` (sorted distinct values): evenly spaced
// from the first to the last.
Axis axis_through(const std::vector<double>& nodes) {
  Axis axis;
  axis.first = nodes.front();
  if (nodes.size() > 1) {
    axis.step = (nodes.back() - nodes.front()) / static_cast<double>(nodes.size() - 1);
    axis.count = static_cast<int>(nodes.size());
  }
  return axis;
}

int node_of(double v, const Axis& axis, double tolerance);

// The axis of the lattice from the points' coordinates along it. A full
// lattice has a node at every distinct value, evenly spaced over their
// range. When some points are off that spacing, the values most points
// share (occurring more than half as often as the most common) are tried
// instead, so a single stray point does not set the step; the candidate
// leaving fewer points off wins, and the first point off it is named.
Axis lattice_axis(std::vector<double> values, double tolerance) {
  std::sort(values.begin(), values.end());
  const double scale = std::max({std::abs(values.front()), std::abs(values.back()), 1.0});
  std::vector<std::pair<double, std::size_t>> distinct;  // value, how often
  for (double v : values)
    if (distinct.empty() || v - distinct.back().first > 1e-9 * scale)
      distinct.push_back({v, 1});
    else
      ++distinct.back().second;
  std::vector<double> all, common;
  std::size_t most = 0;
  for (const auto& [v, n] : distinct) most = std::max(most, n);
  for (const auto& [v, n] : distinct) {
    all.push_back(v);
    if (2 * n > most) common.push_back(v);
  }
  const auto off = [&](const Axis& axis) {
    std::size_t count = 0;
    for (const auto& [v, n] : distinct)
      if (node_of(v, axis, tolerance) < 0) count += n;
    return count;
  };
  const Axis full = axis_through(all);
  const std::size_t full_off = off(full);
  if (full_off == 0) return full;
  const Axis shared = axis_through(common);
  return off(shared) < full_off ? shared : full;
}

// The header without its unit, "velocity (m/s)" -> "velocity".
std::string field_name(const std::string& header) {
  std::string name = header.substr(0, header.find_first_of("(["));
  while (!name.empty() && name.back() == ' ') name.pop_back();
  return name.empty() ? header : name;
}

// The node index of a coordinate, or -1 when it is off the lattice.
int node_of(double v, const Axis& axis, double tolerance) {
  if (axis.count == 1) return std::abs(v - axis.first) <= 1e-9 * std::max(std::abs(v), 1.0) ? 0 : -1;
  const double t = (v - axis.first) / axis.step;
  const long long k = std::llround(t);
  if (std::abs(t - static_cast<double>(k)) > tolerance || k < 0 || k >= axis.count) return -1;
  return static_cast<int>(k);
}

}  // namespace

Grid3D read_grid_points(const std::string& path, const std::string& bytes, std::vector<std::string>& warnings,
                        double tolerance) {
  const Table table = read_table(path, bytes);
  const PositionColumns position = find_position(table, {""}, "grid point");
  NanCounter nan(table);
  std::vector<std::size_t> value_columns;
  for (std::size_t c = 0; c < table.header.size(); ++c)
    if (!position.uses(c)) value_columns.push_back(c);
  if (value_columns.empty())
    throw Error(path + ":" + std::to_string(table.header_line) + ": no value column beside the coordinates");

  std::vector<Vec3> points;
  std::vector<std::size_t> rows;
  std::vector<double> values;  // per point, value_columns.size() each
  std::size_t skipped = 0;
  for (std::size_t row = 0; row < table.cells.size(); ++row) {
    const Vec3 p = position.read(row, nan);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++skipped;
      continue;
    }
    points.push_back(p);
    rows.push_back(row);
    // Values are read row by row first, so text in a value column is named
    // at its line before any complaint about the lattice.
    for (std::size_t c : value_columns) values.push_back(nan.read(row, c));
  }
  if (points.empty()) throw Error(path + ": no grid point with three coordinates");

  Axis axes[3];
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values;
    for (const Vec3& p : points) values.push_back(a == 0 ? p.x : a == 1 ? p.y : p.z);
    axes[a] = lattice_axis(std::move(values), tolerance);
  }
  Grid3D grid;
  grid.name = std::filesystem::path(path).stem().string();
  grid.origin = {axes[0].first, axes[1].first, axes[2].first};
  grid.spacing = {axes[0].step, axes[1].step, axes[2].step};
  grid.dims = {axes[0].count, axes[1].count, axes[2].count};
  std::vector<std::array<int, 3>> node(points.size());
  for (std::size_t n = 0; n < points.size(); ++n) {
    const Vec3 p = points[n];
    node[n] = {node_of(p.x, axes[0], tolerance), node_of(p.y, axes[1], tolerance), node_of(p.z, axes[2], tolerance)};
    if (node[n][0] < 0 || node[n][1] < 0 || node[n][2] < 0)
      throw Error(table.where(rows[n]) + "point (" + text(p.x) + ", " + text(p.y) + ", " + text(p.z) +
                  ") is off the regular lattice of spacing " + text(grid.spacing.x) + ", " + text(grid.spacing.y) +
                  ", " + text(grid.spacing.z) + " m from " + text(grid.origin.x) + ", " + text(grid.origin.y) + ", " +
                  text(grid.origin.z) + " (from the coordinates most points share)");
  }
  const std::size_t nodes = grid.point_count();
  if (nodes > 4 * points.size() + 64)  // before allocating them
    throw Error(path + ": the points are not a full regular lattice: " + std::to_string(points.size()) +
                " points for " + std::to_string(grid.dims[0]) + " x " + std::to_string(grid.dims[1]) + " x " +
                std::to_string(grid.dims[2]) + " nodes");
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> point_of(nodes, kNone);
  for (std::size_t n = 0; n < points.size(); ++n) {
    const Vec3 p = points[n];
    const std::size_t index = grid.index(node[n][0], node[n][1], node[n][2]);
    if (point_of[index] != kNone)
      throw Error(table.where(rows[n]) + "grid node (" + text(p.x) + ", " + text(p.y) + ", " + text(p.z) +
                  ") again (first on line " + std::to_string(table.lines[rows[point_of[index]]]) + ")");
    point_of[index] = n;
  }
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i)
        if (point_of[grid.index(i, j, k)] == kNone) {
          const Vec3 p = grid.point(i, j, k);
          throw Error(path + ": the points are not a full regular lattice: node (" + text(p.x) + ", " + text(p.y) +
                      ", " + text(p.z) + ") is missing (" + std::to_string(points.size()) + " points for " +
                      std::to_string(grid.dims[0]) + " x " + std::to_string(grid.dims[1]) + " x " +
                      std::to_string(grid.dims[2]) + " nodes)");
        }
  const std::size_t columns = value_columns.size();
  for (std::size_t v = 0; v < columns; ++v) {
    Field field;
    field.name = field_name(table.header[value_columns[v]]);
    field.unit = viz::unit_of(table.header[value_columns[v]]);
    field.values.resize(nodes);
    for (std::size_t index = 0; index < nodes; ++index) field.values[index] = values[point_of[index] * columns + v];
    grid.fields.fields.push_back(std::move(field));
  }
  if (skipped) warnings.push_back(path + ": " + std::to_string(skipped) + " rows without coordinates skipped");
  if (const std::string n = nan.describe(); !n.empty()) warnings.push_back(path + ": " + n);
  return grid;
}

std::string detect_content(const std::string& path, const std::string& bytes) {
  const Table table = read_table(path, bytes);
  const auto has_position = [&](const std::vector<std::string>& prefixes) {
    try {
      find_position(table, prefixes, "");
      return true;
    } catch (const Error&) {
      return false;
    }
  };
  if (has_position({"source", "src", "s", "event", "from"}) &&
      has_position({"receiver", "rec", "r", "sensor", "station", "to"}))
    return "rays";
  if (find_column(table, {"name", "sensor", "sensorname", "sensorid", "station", "stationname", "label"}))
    return "sensors";
  return "grid";
}

}  // namespace adit::array
