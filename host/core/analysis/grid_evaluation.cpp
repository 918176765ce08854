#include "core/analysis/grid_evaluation.h"

#include <adit/viz/principal_stress.h>

#include <adit/error.h>

#include <algorithm>
#include <string>

namespace adit::core {

// Grid fields from point results (compression positive): zero where masked.
void store_point_results(Grid3D& grid, const std::vector<PointResult>& results) {
  const std::size_t n = grid.point_count();
  if (results.size() != n)
    throw Error("solver returned " + std::to_string(results.size()) + " results for the " +
                std::to_string(n) + " points of grid '" + grid.name + "'");
  Field stress{"stress", FieldKind::SymTensor, "MPa", std::vector<double>(6 * n, 0.0)};
  Field disp{"displacement", FieldKind::Vector, "m", std::vector<double>(3 * n, 0.0)};
  Field s[3] = {{"sigma1", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma2", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)},
                {"sigma3", FieldKind::Scalar, "MPa", std::vector<double>(n, 0.0)}};
  Field dir[3] = {{"sigma1_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma2_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)},
                  {"sigma3_direction", FieldKind::Vector, "", std::vector<double>(3 * n, 0.0)}};
  grid.mask.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const PointResult& r = results[i];
    if (r.inside) {
      grid.mask[i] = 1;
      continue;
    }
    std::copy(r.stress.begin(), r.stress.end(), stress.values.begin() + 6 * i);
    disp.values[3 * i] = r.displacement.x;
    disp.values[3 * i + 1] = r.displacement.y;
    disp.values[3 * i + 2] = r.displacement.z;
    const viz::PrincipalStresses p = viz::principal_stresses(r.stress);
    for (int k = 0; k < 3; ++k) {
      s[k].values[i] = p.values[k];
      dir[k].values[3 * i] = p.axes[k].x;
      dir[k].values[3 * i + 1] = p.axes[k].y;
      dir[k].values[3 * i + 2] = p.axes[k].z;
    }
  }
  grid.fields.set(std::move(stress));
  grid.fields.set(std::move(disp));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(s[k]));
  for (int k = 0; k < 3; ++k) grid.fields.set(std::move(dir[k]));
}


void evaluate_grid(Grid3D& grid, const Solution& solution, Progress& progress) {
  std::vector<Vec3> points;
  points.reserve(grid.point_count());
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) points.push_back(grid.point(i, j, k));
  store_point_results(grid, solution.evaluate(points, progress));
}

}  // namespace adit::core
