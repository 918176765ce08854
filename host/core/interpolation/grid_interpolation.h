// Scattered samples onto a grid with an interpolator plugin: the one
// evaluation `adit interpolate` and the desktop program's Interpolate
// window share, so both give the same values at the same nodes.
#pragma once

#include "core/interpolation/scattered_samples.h"
#include "core/model/model.h"

#include <adit/grid.h>
#include <adit/interpolator.h>
#include <adit/progress.h>

#include <string>

namespace adit::core {

struct GridInterpolation {
  Grid3D grid;         // spec's lattice with one scalar field named `field`
  bool exact = false;  // the plugin reproduces the data at the data points
  double fit_seconds = 0, evaluate_seconds = 0;
};

// Fits `samples` with `interpolator` (plugin `id`: its errors are named
// after it) and evaluates the interpolant at every point of spec's lattice
// (grid name spec.name), reporting per row and stopping at Cancel. The
// interpolant is gone when it returns: it must not outlive its plugin.
GridInterpolation interpolate_onto_grid(const Interpolator& interpolator, const std::string& id,
                                        const ScatteredSamples& samples, const ParamValues& params,
                                        const GridSpec& spec, const std::string& field,
                                        Progress& progress);

// The samples' bounding box with `cells` (>= 1) along its longest side and
// cells of about that size along the others; an axis along which every
// point lies at one coordinate gets size 0 and no cells (a plane of nodes).
// Throws adit::Error when there is no finite point.
GridSpec grid_around(const std::vector<Vec3>& points, int cells);

}  // namespace adit::core
