// Grid results from a solution: what `adit solve`, `adit viz` and the
// desktop program store on every grid, computed in one place.
#pragma once

#include <adit/grid.h>
#include <adit/progress.h>
#include <adit/solver.h>

#include <vector>

namespace adit::core {

// Sets the grid's fields "stress", "displacement", "sigma1".."sigma3" and
// "sigma1_direction".."sigma3_direction" (compression positive), and its
// mask (1 inside an opening, where the fields are zero), from one result per
// grid point in grid order. Throws adit::Error on a count mismatch.
void store_point_results(Grid3D& grid, const std::vector<PointResult>& results);

// Evaluates the solution at every point of the grid and stores the results.
void evaluate_grid(Grid3D& grid, const Solution& solution, Progress& progress);

}  // namespace adit::core
