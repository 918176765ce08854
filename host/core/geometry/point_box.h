// The axis-aligned box around a set of points, in double precision (safe at
// mine coordinates of 1e6 m). Points with a NaN or infinite coordinate are
// skipped, so the box of broken data is still the box of its good points.
#pragma once

#include <adit/geometry.h>

#include <algorithm>
#include <cmath>

namespace adit::core {

struct PointBox {
  bool any = false;  // false until a finite point was added
  Vec3 lo{}, hi{};

  void add(Vec3 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    if (!any) {
      lo = hi = p;
      any = true;
      return;
    }
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  Vec3 centre() const { return any ? 0.5 * (lo + hi) : Vec3{}; }
  double diagonal() const { return any ? norm(hi - lo) : 0.0; }
};

}  // namespace adit::core
