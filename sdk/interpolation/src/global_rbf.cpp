#include <adit/interpolation/global_rbf.h>

namespace adit::interpolation {

namespace {

class GlobalRbfInterpolant : public Interpolant {
 public:
  GlobalRbfInterpolant(Vec3 frame_centre, RbfModel model)
      : frame_centre_(frame_centre), model_(std::move(model)) {}
  double value(const Vec3& point) const override { return model_.value(point - frame_centre_); }

 private:
  Vec3 frame_centre_;  // the data's local origin, in world coordinates
  RbfModel model_;
};

}  // namespace

std::unique_ptr<Interpolant> fit_global_rbf(RbfKernel kernel, double shape,
                                            const ScatteredData& data, const std::string& what,
                                            const std::string& stage, Progress& progress) {
  progress.report(0.0, stage);
  progress.check();
  auto interpolant = std::make_unique<GlobalRbfInterpolant>(
      data.centre, RbfModel::fit(kernel, shape, data.points(), data.values, what));
  progress.report(1.0, stage);
  return interpolant;
}

}  // namespace adit::interpolation
