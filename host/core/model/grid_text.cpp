#include "core/model/grid_text.h"

#include <adit/error.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

namespace adit::core {

GridSpec parse_grid_box(const std::string& text, const std::string& name, bool allow_flat,
                        const std::string& what) {
  const std::string usage =
      what + " needs ORIGIN,SIZE,CELLS as 9 numbers ox,oy,oz,sx,sy,sz,nx,ny,nz, got '" + text + "'";
  std::vector<double> n;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    const auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
    part = b == std::string::npos ? "" : part.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) throw Error(usage);
    n.push_back(v);
  }
  if (n.size() != 9) throw Error(usage);
  GridSpec spec;
  spec.name = name;
  spec.origin = {n[0], n[1], n[2]};
  spec.size = {n[3], n[4], n[5]};
  double points = 1;
  for (int a = 0; a < 3; ++a) {
    const double size = n[3 + a], cells = n[6 + a];
    if (!allow_flat && (!(size > 0) || cells < 1 || std::floor(cells) != cells || cells > 1e6))
      throw Error(what +
                  ": each size must be > 0 and each cell count a whole number from 1, got '" +
                  text + "'");
    if (!(size >= 0) || !(cells >= 0) || std::floor(cells) != cells || cells > 1e6)
      throw Error(what + ": each size must be >= 0 and each cell count a whole number >= 0, got '" +
                  text + "'");
    if ((size == 0) != (cells == 0))
      throw Error(what + ": an axis with size 0 needs 0 cells and the other way round, got '" +
                  text + "'");
    spec.cells[a] = static_cast<int>(cells);
    points *= cells + 1;
  }
  if (points > 2e8)
    throw Error(what + ": " + std::to_string(std::size_t(points)) + " points is more than 2e8");
  return spec;
}

namespace {

// 15 digits when they read back exactly (0.1, not 0.10000000000000001), else 17.
std::string exact_text(double v) {
  for (int digits : {15, std::numeric_limits<double>::max_digits10}) {
    std::ostringstream out;
    out << std::setprecision(digits) << v;
    if (std::strtod(out.str().c_str(), nullptr) == v || digits > 15) return out.str();
  }
  return {};
}

}  // namespace

std::string grid_box_text(const GridSpec& spec) {
  return exact_text(spec.origin.x) + ',' + exact_text(spec.origin.y) + ',' +
         exact_text(spec.origin.z) + ',' + exact_text(spec.size.x) + ',' + exact_text(spec.size.y) +
         ',' + exact_text(spec.size.z) + ',' + std::to_string(spec.cells[0]) + ',' +
         std::to_string(spec.cells[1]) + ',' + std::to_string(spec.cells[2]);
}

}  // namespace adit::core
