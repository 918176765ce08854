#include "core/model/grid_lattice.h"

namespace adit::core {

Grid3D make_grid(const GridSpec& spec) {
  Grid3D grid;
  grid.name = spec.name;
  grid.origin = spec.origin;
  // A flat axis (0 cells) has one layer of points; its spacing is never
  // used for positions, 1 keeps image files (.vti) well formed.
  auto spacing = [](double size, int cells) { return cells > 0 ? size / cells : 1.0; };
  grid.spacing = {spacing(spec.size.x, spec.cells[0]), spacing(spec.size.y, spec.cells[1]),
                  spacing(spec.size.z, spec.cells[2])};
  grid.dims = {spec.cells[0] + 1, spec.cells[1] + 1, spec.cells[2] + 1};
  grid.mask.assign(grid.point_count(), 0);
  return grid;
}

}  // namespace adit::core
