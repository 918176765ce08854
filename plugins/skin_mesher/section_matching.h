// Making serial sections correspond (beyond the thesis, which requires the
// user to digitize them with equal vertex counts and matching order).
#pragma once

#include <adit/geometry.h>

#include <vector>

namespace adit::skin {

// Section `next` resampled so vertex k corresponds to vertex k of `previous`:
// same direction (reversed if need be), same vertex count, vertices at the
// same arc-length fractions, and (closed sections) the start placed where
// the sum of squared distances between corresponding vertices is least.
std::vector<Vec3> match_to(const std::vector<Vec3>& previous, const std::vector<Vec3>& next, bool closed);

// True when two closed sections run the same way round (their area normals
// agree); for open sections, when their ends correspond start to start.
bool same_direction(const std::vector<Vec3>& a, const std::vector<Vec3>& b, bool closed);

}  // namespace adit::skin
