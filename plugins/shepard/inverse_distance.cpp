#include "inverse_distance.h"

#include <adit/interpolation/scattered_data.h>

#include <adit/parameter_reading.h>

#include <cmath>

namespace adit::shepard {

namespace {
class InverseDistanceInterpolant : public Interpolant {
 public:
  InverseDistanceInterpolant(interpolation::ScatteredData data, double power, std::size_t neighbours)
      : data_(std::move(data)), half_power_(0.5 * power), neighbours_(neighbours ? neighbours : data_.size()) {}

  double value(const Vec3& point) const override {
    double sum = 0, weight_sum = 0;
    for (const interpolation::Neighbour& n : data_.search->nearest(data_.to_local(point), neighbours_)) {
      if (n.squared_distance == 0) return data_.values[n.index];
      const double w = std::pow(n.squared_distance, -half_power_);
      sum += w * data_.values[n.index];
      weight_sum += w;
    }
    return sum / weight_sum;
  }

 private:
  interpolation::ScatteredData data_;
  double half_power_;
  std::size_t neighbours_;
};
}  // namespace

std::string InverseDistance::description() const {
  return "Shepard inverse-distance weighting d^-p over the nearest points; exact at the data, reproduces "
         "constants only.";
}

std::vector<ParamDesc> InverseDistance::parameters() const {
  return {real_param("power", 2.0, "", "Power p of the weights d^-p.", 0.5, 10.0),
          integer_param("neighbours", 32, 0, 1e6, "Nearest points weighed at each evaluation (0: all points).")};
}

std::unique_ptr<Interpolant> InverseDistance::fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                                  const ParamValues& params, Progress& progress) const {
  const ParameterReader p(*this, params);
  const double power = p.real("power");
  const auto neighbours = static_cast<std::size_t>(p.integer("neighbours"));
  interpolation::ScatteredData data = interpolation::prepare_data(id(), points, values, 1, progress);
  progress.report(1.0, "checking points");
  return std::make_unique<InverseDistanceInterpolant>(std::move(data), power, neighbours);
}

}  // namespace adit::shepard
