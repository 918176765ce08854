// One cutting plane through a grid: the plane clipped to the grid's box and
// to the rock (openings removed), sampled on an in-plane lattice, values
// trilinearly interpolated from the grid.
#pragma once

#include <adit/viz/grid_sampler.h>
#include <adit/viz/scalar_source.h>

#include <adit/geometry.h>

#include <cstdint>
#include <vector>

namespace adit::cutting_plane {

struct Plane {
  Vec3 normal;      // unit
  double position;  // the plane is dot(normal, x) = position
};

// In-plane triangles with the interpolated value at each corner.
//   positions, values  #V each
//   triangles          3 indices per triangle
struct Section {
  std::vector<Vec3> positions;
  std::vector<double> values;
  std::vector<std::uint32_t> triangles;
};

// Samples at a lattice of the given step (grid-aligned for planes normal to
// an axis) into `out`, whose storage is reused (a slider sweep cuts many
// planes in a row); throws adit::Error when the lattice would exceed
// max_cells.
void cut(const viz::GridSampler& sampler, const viz::ScalarSource& source, const Plane& plane, double step,
         Section& out, std::size_t max_cells = 4'000'000);

// Two unit vectors completing the normal to a right-handed frame; for the
// axis normals they are the natural map axes (x or y first, then up).
void plane_axes(Vec3 normal, Vec3& u, Vec3& v);

}  // namespace adit::cutting_plane
