// A whole indexed triangle mesh with one value per vertex turned into the
// display's render meshes: filled contour bands (or smooth colours) and
// optional contour lines. Shared by the wall-contour and cutting-plane
// displays. In bands mode a vertex whose triangles lie wholly inside its
// band is emitted once and shared, so the output has about one vertex per
// input vertex instead of three per triangle; only the triangles that cross
// a level are split (append_banded_triangle) and own their corners.
#pragma once

#include <adit/viz/contour_bands.h>

#include <adit/render_geometry.h>

#include <cstdint>
#include <vector>

namespace adit::viz {

//   positions, values  #V each
//   normals            #V, or a single normal for every vertex (a plane)
//   corners            3 vertex indices per triangle, triangle_count of them
// Triangles with a non-finite corner value are left out.
struct ScalarTriangles {
  const std::vector<Vec3>& positions;
  const std::vector<Vec3>& normals;
  const std::vector<double>& values;
  const std::uint32_t* corners;
  std::size_t triangle_count;
};

enum class ContourMode { Bands, Smooth };

// Fills `mesh` with the triangles in the given mode (positions, normals,
// scalars, indices) and, when `lines` is not null, appends the contour
// segments at every level to it.
void contour_triangles(const ScalarTriangles& in, const ContourLevels& levels, ContourMode mode, RenderMesh& mesh,
                       RenderMesh* lines);

}  // namespace adit::viz
