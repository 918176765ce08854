// How much memory an analysis's grids will take, checked before the solve:
// a grid too large for the machine would otherwise be found out only after
// minutes of solving, as a bare std::bad_alloc.
//
//   check_grid_memory(request.grids, adit::available_memory_bytes());  // throws NotEnoughMemory
#pragma once

#include <adit/grid.h>

#include <cstddef>
#include <string>
#include <vector>

namespace adit::core {

// Peak bytes per grid point from evaluation to the written file: the point,
// the solver's result, the stored fields (stress, displacement, sigma1-3 and
// directions, strength factor) and the writer's buffers. Measured with
// `adit solve` on the sphere example (393 B at 80^3, 489 B at 140^3 points,
// maximum resident size less the run without grids), rounded up.
constexpr std::size_t kGridBytesPerPoint = 512;

// Estimated peak bytes of evaluating and keeping these grids.
double grid_memory_bytes(const std::vector<Grid3D>& grids);

// Throws adit::NotEnoughMemory with the estimate, the memory available and
// the largest grid to coarsen when the grids would need more than 90% of
// `available_bytes` (0: unknown, never refuses).
void check_grid_memory(const std::vector<Grid3D>& grids, std::size_t available_bytes);

}  // namespace adit::core
