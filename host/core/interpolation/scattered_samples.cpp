#include "core/interpolation/scattered_samples.h"

#include <adit/error.h>
#include <adit/viz/delimited_text.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace adit::core {
namespace {

std::string trimmed(const std::string& s) {
  const std::size_t first = s.find_first_not_of(" \t\r\"");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\"") - first + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
  return viz::split_cells(line, viz::Delimiter::Comma);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

ScatteredSamples read_samples_csv(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot be opened");
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_number;
    if (!trimmed(line).empty() && trimmed(line)[0] != '#') header = cells_of(line);
  }
  if (header.empty()) throw Error(path + ": empty file (a header x,y,z," + field + " is expected)");
  auto column = [&](const std::string& name, bool exact_case) -> std::size_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (exact_case ? header[i] == name : lower(header[i]) == lower(name)) return i;
    std::string known;
    for (const std::string& h : header) known += (known.empty() ? "" : ", ") + h;
    throw Error(path + ":" + std::to_string(line_number) + ": no column '" + name +
                "' in the header (columns: " + known + ")");
  };
  const std::size_t used[4] = {column("x", false), column("y", false), column("z", false),
                               column(field, true)};
  const char* names[4] = {"x", "y", "z", field.c_str()};

  ScatteredSamples samples;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trimmed(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = cells_of(line);
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (cells.size() != header.size())
      throw Error(where + std::to_string(cells.size()) + " columns, the header has " +
                  std::to_string(header.size()));
    double v[4];
    for (int c = 0; c < 4; ++c) {
      const std::string& text = cells[used[c]];
      char* end = nullptr;
      v[c] = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0')
        throw Error(where + "column '" + names[c] + "': '" + text + "' is not a number");
      if (!std::isfinite(v[c]))
        throw Error(where + "column '" + names[c] + "': '" + text + "' is not finite");
    }
    samples.points.push_back({v[0], v[1], v[2]});
    samples.values.push_back(v[3]);
  }
  if (samples.points.empty()) throw Error(path + ": no data rows after the header");
  return samples;
}

namespace {

const Field& scalar_named(const FieldSet& fields, const std::string& field,
                          const std::string& what) {
  const Field* values = nullptr;
  std::string known;
  for (const Field& f : fields.fields) {
    if (f.kind != FieldKind::Scalar) continue;
    if (f.name == field) values = &f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  if (!values)
    throw Error(what + ": no scalar '" + field + "' (it has " + (known.empty() ? "none" : known) +
                ")");
  return *values;
}

}  // namespace

ScatteredSamples samples_from_points(const PointSet& points, const std::string& field,
                                     const std::string& what) {
  const Field* values = &scalar_named(points.attributes, field, what);
  ScatteredSamples samples;
  for (std::size_t i = 0; i < points.positions.size() && i < values->values.size(); ++i) {
    if (!std::isfinite(values->values[i])) continue;
    samples.points.push_back(points.positions[i]);
    samples.values.push_back(values->values[i]);
  }
  if (samples.points.empty()) throw Error(what + ": no point has a value of '" + field + "'");
  return samples;
}

ScatteredSamples samples_from_grid(const Grid3D& grid, const std::string& field,
                                   const std::string& what) {
  const Field& values = scalar_named(grid.fields, field, what);
  ScatteredSamples samples;
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) {
        const std::size_t n = grid.index(i, j, k);
        if (n >= values.values.size() || !std::isfinite(values.values[n])) continue;
        if (n < grid.mask.size() && grid.mask[n]) continue;
        samples.points.push_back(grid.point(i, j, k));
        samples.values.push_back(values.values[n]);
      }
  if (samples.points.empty()) throw Error(what + ": no node has a value of '" + field + "'");
  return samples;
}

}  // namespace adit::core
