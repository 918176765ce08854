// Isosurfaces stop at the walls: marching cubes runs on values extrapolated
// into the openings (so the surface reaches the wall), which leaves pieces
// of surface inside them. The surface is corefined with the walls (CGAL
// Polygon_mesh_processing), so it gains edges exactly along the walls, and
// the faces inside an opening (CGAL Side_of_triangle_mesh) are removed.
#pragma once

#include <adit/geometry.h>
#include <adit/render_geometry.h>

#include <cstddef>
#include <vector>

namespace adit::marching_cubes {

struct ClipStats {
  std::size_t removed_faces = 0;  // faces inside an opening
  bool exact =
      true;  // false: corefinement failed, whole triangles touching an opening were dropped
};

// Clips `mesh` to the rock outside every closed wall surface. New vertices
// on the walls take the normal and scalar interpolated from the triangle
// they split. Throws adit::Error naming a wall that is not closed.
ClipStats clip_to_rock(RenderMesh& mesh, const std::vector<TriangleSurface>& walls);

}  // namespace adit::marching_cubes
