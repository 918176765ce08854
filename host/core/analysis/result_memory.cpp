#include "core/analysis/result_memory.h"

#include <adit/error.h>
#include <adit/machine_memory.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace adit::core {

double grid_memory_bytes(const std::vector<Grid3D>& grids) {
  double bytes = 0;
  for (const Grid3D& grid : grids) bytes += double(grid.point_count()) * kGridBytesPerPoint;
  return bytes;
}

void check_grid_memory(const std::vector<Grid3D>& grids, std::size_t available_bytes) {
  if (available_bytes == 0 || grids.empty()) return;
  const double need = grid_memory_bytes(grids), allowed = 0.9 * double(available_bytes);
  if (need <= allowed) return;
  const Grid3D& largest = *std::max_element(
      grids.begin(), grids.end(),
      [](const Grid3D& a, const Grid3D& b) { return a.point_count() < b.point_count(); });
  // Coarsening every axis by f divides the points by about f^3.
  const double factor = std::cbrt(need / allowed);
  std::ostringstream message;
  message << "the grids need about " << format_bytes(need) << " (" << kGridBytesPerPoint
          << " bytes per point), more than the " << format_bytes(allowed)
          << " that can be used (90% of the " << format_bytes(double(available_bytes))
          << " available): the largest is grid '" << largest.name << "' with " << largest.dims[0]
          << " x " << largest.dims[1] << " x " << largest.dims[2] << " points; use about "
          << std::max(1, int(std::ceil(factor)))
          << "x fewer cells along each axis, or a smaller box";
  throw NotEnoughMemory(message.str());
}

}  // namespace adit::core
