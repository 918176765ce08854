// Interpolators fit scattered values (event density, tomographic velocity,
// sparse stress samples) and evaluate them anywhere: fit once, evaluate many.
#pragma once

#include <adit/component.h>
#include <adit/geometry.h>
#include <adit/progress.h>

#include <memory>
#include <vector>

namespace adit {

class ADIT_SDK_API Interpolant {
 public:
  virtual ~Interpolant() = default;
  virtual double value(const Vec3& point) const = 0;
};

class ADIT_SDK_API Interpolator : public Component {
 public:
  // True when the interpolant reproduces the data at the data points.
  virtual bool exact() const = 0;
  virtual std::unique_ptr<Interpolant> fit(const std::vector<Vec3>& points,
                                           const std::vector<double>& values,
                                           const ParamValues& params,
                                           Progress& progress) const = 0;
};

}  // namespace adit
