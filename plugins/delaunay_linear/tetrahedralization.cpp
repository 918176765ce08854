#include "tetrahedralization.h"

#include <adit/error.h>

#include <cmath>
#include <utility>

#define TETLIBRARY
#include <tetgen.h>

namespace adit::delaunay_linear {

namespace {
// True when some four points span a volume: TetGen asserts (aborts the
// process) on coplanar input, so it must never see it. The points farthest
// from a point, a line and a plane in turn find four if there are any.
bool spans_volume(const std::vector<Vec3>& p) {
  if (p.size() < 4) return false;
  auto farthest = [&](auto distance_of) {
    std::size_t best = 0;
    double best_distance = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (const double d = distance_of(p[i]); d > best_distance) best = i, best_distance = d;
    return std::make_pair(best, best_distance);
  };
  const Vec3 a = p[0];
  const auto [ib, extent] = farthest([&](const Vec3& q) { return distance(q, a); });
  if (!(extent > 0)) return false;
  const Vec3 b = p[ib];
  const Vec3 axis = normalized(b - a);
  const auto [ic, off_line] = farthest([&](const Vec3& q) { return norm(cross(q - a, axis)); });
  if (!(off_line > 1e-9 * extent)) return false;
  const Vec3 normal = normalized(cross(axis, p[ic] - a));
  const auto off_plane = farthest([&](const Vec3& q) { return std::abs(dot(q - a, normal)); }).second;
  return off_plane > 1e-9 * extent;
}
}  // namespace

Tetrahedralization delaunay_tetrahedralization(const std::vector<Vec3>& points, const std::string& component) {
  if (!spans_volume(points))
    throw Error(component + ": the points span no volume (all coplanar or collinear): no tetrahedra; "
                "use an interpolator that takes planar data (e.g. adit.interpolator.hardy_multiquadric)");
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];  // tetgenio frees it
  for (std::size_t i = 0; i < points.size(); ++i) {
    in.pointlist[3 * i] = points[i].x;
    in.pointlist[3 * i + 1] = points[i].y;
    in.pointlist[3 * i + 2] = points[i].z;
  }
  // Q: quiet; z: indices from 0; n: neighbours. No p or q, so no Steiner points.
  char switches[] = "Qzn";
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw Error(component + ": TetGen could not tetrahedralize the points (error " + std::to_string(code) +
                "); are they all coplanar?");
  }
  if (out.numberoftetrahedra <= 0)
    throw Error(component + ": the points span no volume (all coplanar or collinear): no tetrahedra");
  if (out.numberofpoints != in.numberofpoints)
    throw Error(component + ": TetGen kept " + std::to_string(out.numberofpoints) + " of " +
                std::to_string(in.numberofpoints) + " points");
  Tetrahedralization result;
  result.tetrahedra.resize(out.numberoftetrahedra);
  result.neighbours.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int i = 0; i < 4; ++i) {
      result.tetrahedra[t][i] = out.tetrahedronlist[4 * t + i];
      const int n = out.neighborlist[4 * t + i];
      result.neighbours[t][i] = n >= 0 && n < out.numberoftetrahedra ? n : -1;
    }
  return result;
}

}  // namespace adit::delaunay_linear
