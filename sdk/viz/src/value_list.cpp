#include <adit/viz/value_list.h>

#include <adit/error.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace adit::viz {

std::vector<double> parse_value_list(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::string token;
  auto flush = [&]() {
    if (token.empty()) return;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
      throw Error(what + ": '" + token + "' is not a number");
    values.push_back(v);
    token.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ';' || c == ' ' || c == '\t') flush();
    else token += c;
  }
  flush();
  return values;
}

const Grid3D& select_grid(const VisualInput& input, const std::string& name) {
  if (input.grids.empty()) throw Error("the input has no grid results");
  if (name.empty()) return input.grids.front();
  std::string list;
  for (const Grid3D& g : input.grids) {
    if (g.name == name) return g;
    list += (list.empty() ? "'" : ", '") + g.name + "'";
  }
  throw Error("no grid named '" + name + "' (grids: " + list + ")");
}

bool is_volume_grid(const Grid3D& grid) { return grid.dims[0] > 1 && grid.dims[1] > 1 && grid.dims[2] > 1; }

namespace {

std::string point_counts(const Grid3D& grid) {
  return std::to_string(grid.dims[0]) + " x " + std::to_string(grid.dims[1]) + " x " + std::to_string(grid.dims[2]) +
         " points";
}

}  // namespace

const Grid3D& select_volume_grid(const VisualInput& input, const std::string& name, const std::string& drawing,
                                 bool flat_allowed) {
  const std::string needs = drawing + " need a grid with points along x, y and z";
  if (!name.empty()) {
    const Grid3D& grid = select_grid(input, name);
    if (!flat_allowed && !is_volume_grid(grid))
      throw Error("grid '" + name + "' is flat (" + point_counts(grid) + "): " + needs);
    return grid;
  }
  if (input.grids.empty()) throw Error("the input has no grid results: " + needs);
  for (const Grid3D& grid : input.grids)
    if (is_volume_grid(grid)) return grid;
  if (flat_allowed) return input.grids.front();
  std::string list;
  for (const Grid3D& g : input.grids) list += (list.empty() ? "'" : ", '") + g.name + "' (" + point_counts(g) + ")";
  throw Error("every grid is flat (" + list + "): " + needs + "; add one to the model's grids");
}

double smallest_spacing(const Grid3D& grid) {
  const double spacing[3] = {grid.spacing.x, grid.spacing.y, grid.spacing.z};
  double smallest = 0;
  for (int axis = 0; axis < 3; ++axis)
    if (grid.dims[axis] > 1 && (smallest == 0 || spacing[axis] < smallest)) smallest = spacing[axis];
  return smallest > 0 ? smallest : 1.0;
}

}  // namespace adit::viz
