#include "hardy_multiquadric.h"

#include "partition_of_unity.h"
#include <adit/interpolation/global_rbf.h>
#include <adit/interpolation/scattered_data.h>

#include <adit/parameter_reading.h>

namespace adit::hardy_multiquadric {

std::string HardyMultiquadric::description() const {
  return "Hardy multiquadric sqrt(r^2 + c^2) with a linear term; exact at the data, reproduces linear fields. "
         "Global (dense solve) for small sets, localized (partition of unity over nearest-neighbour patches) "
         "for large ones.";
}

std::vector<ParamDesc> HardyMultiquadric::parameters() const {
  return {choice_param("method", "auto", {"auto", "global", "local"},
                       "global: one dense system (small sets); local: partition of unity over patches of "
                       "nearest neighbours (large sets); auto: global up to 1500 points."),
          text_param("c", "",
                     "Shape parameter c of sqrt(r^2 + c^2), in the data's length unit; empty for the data's "
                     "mean nearest-neighbour distance."),
          integer_param("neighbours", 100, 10, 500,
                        "Points in each patch of the local method (more: smoother and more accurate, slower).")};
}

std::unique_ptr<Interpolant> HardyMultiquadric::fit(const std::vector<Vec3>& points,
                                                    const std::vector<double>& values, const ParamValues& params,
                                                    Progress& progress) const {
  const ParameterReader p(*this, params);
  const std::string method = p.choice("method");
  const std::optional<double> given_c = p.optional_real("c");
  const auto neighbours = static_cast<std::size_t>(p.integer("neighbours"));
  if (given_c && !(*given_c > 0)) throw Error(id() + ": parameter 'c' must be positive, got " + p.text("c"));

  const interpolation::ScatteredData data = interpolation::prepare_data(id(), points, values, 1, progress);
  const double c = given_c ? *given_c : interpolation::mean_nearest_spacing(*data.search);
  const bool global = method == "global" || (method == "auto" && data.size() <= kGlobalLimitForAuto);
  if (!global) return std::make_unique<PartitionOfUnityInterpolant>(data, neighbours, c, id(), progress);
  if (data.size() > kGlobalLimit)
    throw Error(id() + ": " + std::to_string(data.size()) + " points are too many for method global (at most " +
                std::to_string(kGlobalLimit) + ", one dense system); use method local or auto");

  return interpolation::fit_global_rbf(interpolation::RbfKernel::Multiquadric, c, data, id() + ": the global system", "solving the multiquadric system", progress);
}

}  // namespace adit::hardy_multiquadric
