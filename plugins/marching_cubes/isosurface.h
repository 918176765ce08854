// Marching cubes over a sampled scalar volume, with the corners of opening
// voxels already holding extrapolated values (see GridSampler).
#pragma once

#include <adit/geometry.h>
#include <adit/progress.h>
#include <adit/render_geometry.h>

#include <array>
#include <cstdint>

namespace adit::marching_cubes {

//   values  #points, x-fastest; NaN where there is no value (a voxel with a
//           NaN corner is skipped)
//   mask    #points or null; voxels whose 8 corners are all masked are skipped
struct ScalarVolume {
  std::array<int, 3> dims{0, 0, 0};
  Vec3 origin, spacing{1, 1, 1};
  const double* values = nullptr;
  const std::uint8_t* mask = nullptr;
};

// The surface value == iso: vertices shared between voxels, triangles with
// right-hand normals towards higher values, vertex normals from central-
// difference gradients (pointing to higher values), ambiguous faces split by
// the asymptotic decider. Scalars are left empty. Checks progress per slab.
RenderMesh extract_isosurface(const ScalarVolume& volume, double iso, Progress& progress);

}  // namespace adit::marching_cubes
