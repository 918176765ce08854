// Scattered samples of one scalar (overcoring stresses, tomography
// velocities, any numeric column of a point dataset): what an interpolator
// plugin fits. Read from a CSV (`adit interpolate`, the desktop program's
// Interpolate window) or taken from a point set in the document.
#pragma once

#include <adit/geometry.h>
#include <adit/grid.h>

#include <string>
#include <vector>

namespace adit::core {

struct ScatteredSamples {
  std::vector<Vec3> points;
  std::vector<double> values;  // one per point
};

// A CSV with a header naming its columns: x, y, z (any case) and `field`
// (its exact name) are read, other columns ignored. Blank lines and lines
// starting with '#' are skipped; every other row must hold a finite number
// in each used column. Throws adit::Error naming the file, the line and the
// column.
ScatteredSamples read_samples_csv(const std::string& path, const std::string& field);

// The points of `points` with a finite value of its scalar attribute
// `field` (rows with NaN are left out). Throws adit::Error naming `what`
// (the dataset) and the scalar attributes there are when `field` is not
// one, or when no point has a finite value.
ScatteredSamples samples_from_points(const PointSet& points, const std::string& field,
                                     const std::string& what);

// The nodes of `grid` with a finite value of its scalar field `field`,
// leaving out those inside an opening (mask 1). Throws as above.
ScatteredSamples samples_from_grid(const Grid3D& grid, const std::string& field,
                                   const std::string& what);

}  // namespace adit::core
