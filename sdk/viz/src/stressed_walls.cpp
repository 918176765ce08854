#include <adit/viz/stressed_walls.h>

#include <adit/viz/scalar_source.h>

namespace adit::viz {

std::vector<TriangleSurface> stressed_walls(const VisualInput& input) {
  std::vector<TriangleSurface> walls;
  for (const TriangleSurface& s : input.surfaces)
    if (stress_field(s.point_fields) || stress_field(s.cell_fields)) walls.push_back(s);
  return walls;
}

}  // namespace adit::viz
