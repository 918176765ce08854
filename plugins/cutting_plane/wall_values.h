// A field's values on the walls themselves, as the walls show them: at a
// point on a wall triangle, the field's vertex values interpolated
// linearly. The exact plane takes these at its vertices on the walls, so
// its colours continue the wall contours' without a step: the solution's
// tensor interpolated at such a point and then reduced to sigma1 differs
// from the wall's interpolated sigma1 by tens of percent next to an
// opening's edges, whose nodes carry one tensor for two faces.
#pragma once

#include <adit/geometry.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace adit::cutting_plane {

class WallValues {
 public:
  // The walls that carry `field` at their vertices (a stored field or one
  // derived from their "stress", e.g. sigma1); the others are ignored.
  WallValues(const std::vector<TriangleSurface>& walls, const std::string& field);
  ~WallValues();
  WallValues(const WallValues&) = delete;
  WallValues& operator=(const WallValues&) = delete;

  // The wall's value at p when p lies on a wall (within 1e-9 of that
  // triangle's size), else nullopt.
  std::optional<double> at(const Vec3& p) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace adit::cutting_plane
