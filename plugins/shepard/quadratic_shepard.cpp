#include "quadratic_shepard.h"

#include <adit/interpolation/scattered_data.h>

#include <adit/parameter_reading.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace adit::shepard {

namespace {
using Coefficients = std::array<double, 9>;  // x y z xx yy zz xy yz xz, about the node

std::array<double, 9> quadratic_terms(const Vec3& d) {
  return {d.x, d.y, d.z, d.x * d.x, d.y * d.y, d.z * d.z, d.x * d.y, d.y * d.z, d.x * d.z};
}

// Weighted least-squares quadratic through node k (in units of radius).
Coefficients fit_nodal_quadratic(const interpolation::ScatteredData& data, std::size_t k, std::size_t count) {
  const std::vector<Vec3>& points = data.points();
  // count others plus the node itself, and one more to set the radius.
  std::vector<interpolation::Neighbour> found = data.search->nearest(points[k], count + 2);
  found.erase(std::remove_if(found.begin(), found.end(), [k](const auto& n) { return n.index == k; }), found.end());
  Coefficients c{};
  if (found.empty()) return c;
  const double radius = std::sqrt(found.back().squared_distance) * (found.size() > count ? 1.0 : 1.1);
  if (found.size() > count) found.resize(count);
  Eigen::MatrixXd a(found.size(), 9);
  Eigen::VectorXd b(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    const double d = std::sqrt(found[i].squared_distance);
    const double w = (radius - d) / (radius * d) * radius;  // sqrt of the weight, made dimensionless
    const std::array<double, 9> t = quadratic_terms((1.0 / radius) * (points[found[i].index] - points[k]));
    for (int j = 0; j < 9; ++j) a(i, j) = w * t[j];
    b(i) = w * (data.values[found[i].index] - data.values[k]);
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(a);
  solver.setThreshold(1e-10);
  const Eigen::VectorXd x = solver.solve(b);
  // Back to physical units: linear terms / radius, quadratic / radius^2.
  for (int j = 0; j < 9; ++j) c[j] = x(j) / (j < 3 ? radius : radius * radius);
  return c;
}

class QuadraticShepardInterpolant : public Interpolant {
 public:
  QuadraticShepardInterpolant(interpolation::ScatteredData data, std::size_t quadratic_neighbours,
                              std::size_t weight_neighbours, Progress& progress)
      : data_(std::move(data)) {
    const std::size_t n = data_.size();
    const std::vector<Vec3>& points = data_.points();
    quadratics_.resize(n);
    radii_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (k % 512 == 0) {
        progress.check();
        progress.report(static_cast<double>(k) / n, "fitting nodal quadratics");
      }
      quadratics_[k] = fit_nodal_quadratic(data_, k, quadratic_neighbours);
      // The radius that takes in weight_neighbours others: the next one's distance.
      const auto found = data_.search->nearest(points[k], weight_neighbours + 2);
      radii_[k] = found.size() > weight_neighbours + 1 ? std::sqrt(found.back().squared_distance)
                                                       : 1.1 * std::sqrt(found.back().squared_distance);
      if (!(radii_[k] > 0)) radii_[k] = data_.extent > 0 ? data_.extent : 1.0;
      max_radius_ = std::max(max_radius_, radii_[k]);
    }
    progress.report(1.0, "fitting nodal quadratics");
  }

  double value(const Vec3& point) const override {
    const Vec3 q = data_.to_local(point);
    double sum = 0, weight_sum = 0;
    for (const interpolation::Neighbour& n : data_.search->within(q, max_radius_)) {
      if (n.squared_distance == 0) return data_.values[n.index];
      const double d = std::sqrt(n.squared_distance), r = radii_[n.index];
      if (d >= r) continue;
      const double s = (r - d) / (r * d);
      sum += s * s * nodal(n.index, q);
      weight_sum += s * s;
    }
    if (weight_sum > 0) return sum / weight_sum;
    return nodal(data_.search->nearest_index(q), q);
  }

 private:
  double nodal(std::size_t k, const Vec3& q) const {
    const std::array<double, 9> t = quadratic_terms(q - data_.points()[k]);
    double v = data_.values[k];
    for (int j = 0; j < 9; ++j) v += quadratics_[k][j] * t[j];
    return v;
  }

  interpolation::ScatteredData data_;
  std::vector<Coefficients> quadratics_;
  std::vector<double> radii_;
  double max_radius_ = 0;
};
}  // namespace

std::string QuadraticShepard::description() const {
  return "Franke and Nielson's modified quadratic Shepard: nodal quadratics by weighted least squares, "
         "blended with weights limited to radius R_w; exact at the data, reproduces quadratic fields.";
}

std::vector<ParamDesc> QuadraticShepard::parameters() const {
  return {integer_param("quadratic_neighbours", 17, 9, 200,
                        "Nearest points each nodal quadratic is fitted to (N_q; at least 9 unknowns)."),
          integer_param("weight_neighbours", 32, 1, 500,
                        "Nearest points inside each node's weight radius R_w (N_w).")};
}

std::unique_ptr<Interpolant> QuadraticShepard::fit(const std::vector<Vec3>& points, const std::vector<double>& values,
                                                   const ParamValues& params, Progress& progress) const {
  const ParameterReader p(*this, params);
  const auto nq = static_cast<std::size_t>(p.integer("quadratic_neighbours"));
  const auto nw = static_cast<std::size_t>(p.integer("weight_neighbours"));
  interpolation::ScatteredData data = interpolation::prepare_data(id(), points, values, 1, progress);
  return std::make_unique<QuadraticShepardInterpolant>(std::move(data), nq, nw, progress);
}

}  // namespace adit::shepard
