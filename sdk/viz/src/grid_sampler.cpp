#include <adit/viz/grid_sampler.h>

#include <adit/error.h>

#include <algorithm>
#include <string>

namespace adit::viz {

GridSampler::GridSampler(const Grid3D& grid) : grid_(grid) {
  const std::string where = "grid '" + grid.name + "'";
  for (int a = 0; a < 3; ++a)
    if (grid.dims[a] < 1) throw Error(where + ": dimension " + std::to_string(a) + " is " + std::to_string(grid.dims[a]));
  if (!(grid.spacing.x > 0 && grid.spacing.y > 0 && grid.spacing.z > 0))
    throw Error(where + ": grid spacing must be positive");
  if (!grid.mask.empty() && grid.mask.size() != grid.point_count())
    throw Error(where + ": mask has " + std::to_string(grid.mask.size()) + " entries, expected " +
                std::to_string(grid.point_count()));
  has_mask_ = !grid.mask.empty();
}

bool GridSampler::locate(Vec3 p, Cell& cell) const {
  const double coord[3] = {(p.x - grid_.origin.x) / grid_.spacing.x, (p.y - grid_.origin.y) / grid_.spacing.y,
                           (p.z - grid_.origin.z) / grid_.spacing.z};
  int index[3];
  double frac[3];
  constexpr double kSlack = 1e-9;  // in cells: points on the faces belong to the grid
  for (int a = 0; a < 3; ++a) {
    const int cells = grid_.dims[a] - 1;
    if (!(coord[a] >= -kSlack && coord[a] <= cells + kSlack)) return false;
    const double c = std::clamp(coord[a], 0.0, static_cast<double>(cells));
    index[a] = std::min(static_cast<int>(c), std::max(cells - 1, 0));
    frac[a] = cells > 0 ? c - index[a] : 0.0;
  }
  cell = {index[0], index[1], index[2], frac[0], frac[1], frac[2]};
  return true;
}

std::size_t GridSampler::corner_index(const Cell& cell, int c) const {
  const int i = std::min(cell.i + (c & 1), grid_.dims[0] - 1);
  const int j = std::min(cell.j + ((c >> 1) & 1), grid_.dims[1] - 1);
  const int k = std::min(cell.k + ((c >> 2) & 1), grid_.dims[2] - 1);
  return grid_.index(i, j, k);
}

double GridSampler::rock_fraction(const Cell& cell) const {
  if (!has_mask_) return 1.0;
  double corner[8];
  std::size_t at[8];
  corner_indices(cell, at);
  for (int c = 0; c < 8; ++c) corner[c] = masked(at[c]) ? 0.0 : 1.0;
  return trilinear(corner, cell.fx, cell.fy, cell.fz);
}

}  // namespace adit::viz
