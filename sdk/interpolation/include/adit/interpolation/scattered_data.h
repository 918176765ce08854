// Scattered data as every interpolator receives it, checked once: as many
// values as points, enough points, finite numbers, no duplicate points. The
// points are moved into a local frame (origin at the centre of their
// bounding box) so that mine coordinates in the millions of metres keep
// their digits in distances and polynomial terms.
//
// Duplicates are refused, not merged: two points closer than 1e-9 of the
// data's extent give an adit::Error naming both indices (from 0), their
// position and values. Merging would hide a data error (the same sample
// entered twice with two readings) and change which data an exact
// interpolant reproduces.
#pragma once

#include <adit/interpolation/neighbour_search.h>

#include <adit/geometry.h>
#include <adit/progress.h>

#include <memory>
#include <string>
#include <vector>

namespace adit::interpolation {

struct ScatteredData {
  Vec3 centre;                      // world position of the local origin
  std::vector<double> values;
  double extent = 0;                // diagonal of the bounding box
  std::shared_ptr<const NeighbourSearch> search;  // over the local points

  const std::vector<Vec3>& points() const { return search->points(); }  // local
  std::size_t size() const { return values.size(); }
  Vec3 to_local(const Vec3& world) const { return world - centre; }
};

// `component` names the interpolator in messages. Reports the stage
// "checking points" and honours cancellation.
ScatteredData prepare_data(const std::string& component, const std::vector<Vec3>& points,
                           const std::vector<double>& values, std::size_t min_points, Progress& progress);

// Mean distance from each point to its nearest other point (0 for fewer
// than two points): the data's typical spacing, the default length scale.
double mean_nearest_spacing(const NeighbourSearch& search);

// "(x, y, z)" with enough digits to tell mine coordinates apart.
std::string point_text(const Vec3& p);

}  // namespace adit::interpolation
