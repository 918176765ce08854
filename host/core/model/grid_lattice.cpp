#include "core/model/grid_lattice.h"

namespace adit::core {

Grid3D make_grid(const GridSpec& spec) {
  Grid3D grid;
  grid.name = spec.name;
  grid.origin = spec.origin;
  grid.spacing = {spec.size.x / spec.cells[0], spec.size.y / spec.cells[1],
                  spec.size.z / spec.cells[2]};
  grid.dims = {spec.cells[0] + 1, spec.cells[1] + 1, spec.cells[2] + 1};
  grid.mask.assign(grid.point_count(), 0);
  return grid;
}

}  // namespace adit::core
