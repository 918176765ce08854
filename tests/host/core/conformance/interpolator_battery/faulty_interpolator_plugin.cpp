// An interpolator that breaks the contract on purpose: it claims exact() but
// adds an offset, gives NaN far from the data, differs from fit to fit,
// accepts coinciding points and mismatched sizes, and ignores cancellation.
#include <adit/interpolator.h>
#include <adit/plugin.h>

#include <cmath>
#include <limits>

namespace {

int fits = 0;  // makes each fit different

class Faulty : public adit::Interpolant {
 public:
  Faulty(std::vector<adit::Vec3> points, std::vector<double> values, double offset)
      : points_(std::move(points)), values_(std::move(values)), offset_(offset) {}
  double value(const adit::Vec3& p) const override {
    if (std::abs(p.x) > 15) return std::numeric_limits<double>::quiet_NaN();
    std::size_t best = 0;
    for (std::size_t i = 1; i < points_.size() && i < values_.size(); ++i)
      if (adit::distance(points_[i], p) < adit::distance(points_[best], p)) best = i;
    return values_[best] + offset_;
  }

 private:
  std::vector<adit::Vec3> points_;
  std::vector<double> values_;
  double offset_;
};

class FaultyInterpolator : public adit::Interpolator {
 public:
  std::string id() const override { return "test.interpolator.faulty"; }
  std::string name() const override { return "Faulty interpolator"; }
  bool exact() const override { return true; }
  std::unique_ptr<adit::Interpolant> fit(const std::vector<adit::Vec3>& points, const std::vector<double>& values,
                                         const adit::ParamValues&, adit::Progress&) const override {
    return std::make_unique<Faulty>(points, values, 1e-3 * (1 + fits++));
  }
};

}  // namespace

ADIT_PLUGIN("test.faulty_interpolator_plugin", "Faulty interpolator", "1.0.0", "interpolator") {
  registrar.add<FaultyInterpolator>();
}
