#include "core/interpolation/grid_interpolation.h"

#include "core/geometry/point_box.h"
#include "core/model/grid_lattice.h"
#include "core/plugins/plugin_boundary.h"

#include <adit/error.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace adit::core {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

GridInterpolation interpolate_onto_grid(const Interpolator& interpolator, const std::string& id,
                                        const ScatteredSamples& samples, const ParamValues& params,
                                        const GridSpec& spec, const std::string& field,
                                        Progress& progress) {
  GridInterpolation out;
  out.grid = make_grid(spec);
  out.grid.name = spec.name;
  out.exact = interpolator.exact();
  Grid3D& grid = out.grid;
  Field values{field, FieldKind::Scalar, "", std::vector<double>(grid.point_count())};
  const auto start = std::chrono::steady_clock::now();
  {
    const std::unique_ptr<Interpolant> interpolant = call_plugin(
        id, [&] { return interpolator.fit(samples.points, samples.values, params, progress); });
    out.fit_seconds = seconds_since(start);
    const int rows = grid.dims[1] * grid.dims[2];
    call_plugin(id, [&] {
      for (int k = 0; k < grid.dims[2]; ++k)
        for (int j = 0; j < grid.dims[1]; ++j) {
          progress.check();
          progress.report(double(j + grid.dims[1] * k) / std::max(rows, 1), "evaluating the grid");
          for (int i = 0; i < grid.dims[0]; ++i)
            values.values[grid.index(i, j, k)] = interpolant->value(grid.point(i, j, k));
        }
    });
  }
  out.evaluate_seconds = seconds_since(start) - out.fit_seconds;
  grid.fields.fields.push_back(std::move(values));
  return out;
}

GridSpec grid_around(const std::vector<Vec3>& points, int cells) {
  PointBox box;
  for (Vec3 p : points) box.add(p);
  if (!box.any) throw Error("no point with finite coordinates to put a grid around");
  const Vec3 extent = box.hi - box.lo;
  const double e[3] = {extent.x, extent.y, extent.z};
  const double longest = std::max({e[0], e[1], e[2]});
  GridSpec spec;
  spec.origin = box.lo;
  double size[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    // Below a millionth of the longest side an axis counts as flat.
    const bool flat = !(e[a] > 1e-6 * longest);
    spec.cells[a] = flat ? 0 : std::max(1, int(std::lround(cells * e[a] / longest)));
    size[a] = flat ? 0.0 : e[a];
  }
  spec.size = {size[0], size[1], size[2]};
  return spec;
}

}  // namespace adit::core
