#include "polyharmonic_spline.h"

#include <adit/interpolation/global_rbf.h>
#include <adit/interpolation/scattered_data.h>

#include <adit/parameter_reading.h>

namespace adit::polyharmonic_spline {

std::string PolyharmonicSpline::description() const {
  return "Polyharmonic spline r (3D thin-plate analogue) or r^3 with a linear term; global, exact at the data, "
         "reproduces linear fields.";
}

std::vector<ParamDesc> PolyharmonicSpline::parameters() const {
  return {choice_param("order", "1", {"1", "3"}, "Kernel r^order: 1 (biharmonic, thin-plate in 3D) or 3."),
          integer_param("max_points", 4000, 1, 20000,
                        "Largest data set fitted (one dense system: 8 (n+4)^2 bytes, O(n^3) time).")};
}

std::unique_ptr<Interpolant> PolyharmonicSpline::fit(const std::vector<Vec3>& points,
                                                     const std::vector<double>& values, const ParamValues& params,
                                                     Progress& progress) const {
  const ParameterReader p(*this, params);
  const auto kernel = p.choice("order") == "3" ? interpolation::RbfKernel::Polyharmonic3
                                               : interpolation::RbfKernel::Polyharmonic1;
  const auto max_points = static_cast<std::size_t>(p.integer("max_points"));
  if (points.size() > max_points)
    throw Error(id() + ": " + std::to_string(points.size()) + " points exceed max_points = " +
                std::to_string(max_points) +
                " (one dense system); raise max_points or use adit.interpolator.hardy_multiquadric (method local)");
  const interpolation::ScatteredData data = interpolation::prepare_data(id(), points, values, 1, progress);
  return interpolation::fit_global_rbf(kernel, 0.0, data, id() + ": the system", "solving the spline system", progress);
}

}  // namespace adit::polyharmonic_spline
