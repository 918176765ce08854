#include "grid_argument.h"

#include "arguments.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace adit::cli {

core::GridSpec parse_grid_argument(const std::string& text, const std::string& name,
                                   bool allow_flat) {
  const std::string usage =
      "--grid needs ORIGIN,SIZE,CELLS as 9 numbers ox,oy,oz,sx,sy,sz,nx,ny,nz, got '" + text + "'";
  std::vector<double> n;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    const auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
    part = b == std::string::npos ? "" : part.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(usage);
    n.push_back(v);
  }
  if (n.size() != 9) throw UsageError(usage);
  core::GridSpec spec;
  spec.name = name;
  spec.origin = {n[0], n[1], n[2]};
  spec.size = {n[3], n[4], n[5]};
  double points = 1;
  for (int a = 0; a < 3; ++a) {
    const double size = n[3 + a], cells = n[6 + a];
    if (!allow_flat && (!(size > 0) || cells < 1 || std::floor(cells) != cells || cells > 1e6))
      throw UsageError(
          "--grid: each size must be > 0 and each cell count a whole number from 1, got '" + text +
          "'");
    if (!(size >= 0) || !(cells >= 0) || std::floor(cells) != cells || cells > 1e6)
      throw UsageError(
          "--grid: each size must be >= 0 and each cell count a whole number >= 0, got '" + text +
          "'");
    if ((size == 0) != (cells == 0))
      throw UsageError("--grid: an axis with size 0 needs 0 cells and the other way round, got '" +
                       text + "'");
    spec.cells[a] = static_cast<int>(cells);
    points *= cells + 1;
  }
  if (points > 2e8)
    throw UsageError("--grid: " + std::to_string(std::size_t(points)) + " points is more than 2e8");
  return spec;
}

}  // namespace adit::cli
